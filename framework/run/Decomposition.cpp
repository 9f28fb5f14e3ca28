#include "framework/run/Decomposition.hpp"

#include <stdexcept>
#include <string>

#include "framework/base/Communicator.hpp"

#ifdef PECM_WITH_MPI
#include <zoltan.h>
#endif

namespace pecm {

#ifdef PECM_WITH_MPI
namespace {

// The points this rank hands Zoltan: x[begin .. end), their global ids (place[k], else
// begin + k) and weights (none: equal).
struct ZoltanInput {
  const double* x;
  std::size_t begin, end;
  int dimension;
  const std::int64_t* place = nullptr;
  const double* weight = nullptr;
};

int objectCount(void* data, int* ierr) {
  const auto* in = static_cast<const ZoltanInput*>(data);
  *ierr = ZOLTAN_OK;
  return static_cast<int>(in->end - in->begin);
}

void objectList(void* data, int /*gidSize*/, int /*lidSize*/, ZOLTAN_ID_PTR gid, ZOLTAN_ID_PTR lid,
                int weightDim, float* weights, int* ierr) {
  const auto* in = static_cast<const ZoltanInput*>(data);
  for (std::size_t k = 0; k < in->end - in->begin; ++k) {
    gid[k] = static_cast<ZOLTAN_ID_TYPE>(in->place ? in->place[k] : in->begin + k);
    lid[k] = static_cast<ZOLTAN_ID_TYPE>(k);
    if (weightDim > 0) weights[k] = static_cast<float>(in->weight[in->begin + k]);
  }
  *ierr = ZOLTAN_OK;
}

int geometryDimension(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<const ZoltanInput*>(data)->dimension;
}

void geometry(void* data, int /*gidSize*/, int /*lidSize*/, int count, ZOLTAN_ID_PTR /*gid*/,
              ZOLTAN_ID_PTR lid, int dims, double* out, int* ierr) {
  const auto* in = static_cast<const ZoltanInput*>(data);
  for (int k = 0; k < count; ++k) {
    const std::size_t i = in->begin + lid[k];
    for (int d = 0; d < dims; ++d)
      out[dims * k + d] = in->x[static_cast<std::size_t>(dims) * i + d];
  }
  *ierr = ZOLTAN_OK;
}

void check(int rc, const char* call) {
  if (rc != ZOLTAN_OK) throw std::runtime_error(std::string("Zoltan: ") + call + " failed");
}

}  // namespace
#endif

#ifdef PECM_WITH_MPI
struct Decomposition::Input : ZoltanInput {};
#else
struct Decomposition::Input {};
#endif

Decomposition::Decomposition(const double* x, std::size_t n, int dimension)
    : dimension_(dimension), owners_(n, 0) {
  const Communicator& comm = Communicator::world();
  if (!comm.distributed()) return;
#ifdef PECM_WITH_MPI
  const auto ranks = static_cast<std::size_t>(comm.size());
  const auto rank = static_cast<std::size_t>(comm.rank());
  partition(Input{{x, rank * n / ranks, (rank + 1) * n / ranks, dimension}});
  for (std::size_t i = 0; i < n; ++i)
    owners_[i] = owner(x + static_cast<std::size_t>(dimension) * i);
#else
  (void)x;
#endif
}

Decomposition::Decomposition(const double* x, const std::int64_t* place, const double* weight,
                             std::size_t n, int dimension)
    : dimension_(dimension) {
  if (!Communicator::world().distributed()) return;
#ifdef PECM_WITH_MPI
  partition(Input{{x, 0, n, dimension, place, weight}});
#else
  (void)x;
  (void)place;
  (void)weight;
  (void)n;
#endif
}

void Decomposition::partition(const Input& given) {
#ifdef PECM_WITH_MPI
  static const bool initialized = [] {
    float version = 0.0f;
    check(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
    return true;
  }();
  (void)initialized;
  Zoltan_Struct* zz = Zoltan_Create(MPI_COMM_WORLD);
  zoltan_ = zz;
  ZoltanInput in = given;
  Zoltan_Set_Param(zz, "DEBUG_LEVEL", "0");
  Zoltan_Set_Param(zz, "LB_METHOD", "RCB");
  Zoltan_Set_Param(zz, "KEEP_CUTS", "1");
  Zoltan_Set_Param(zz, "RETURN_LISTS", "NONE");
  Zoltan_Set_Param(zz, "NUM_GID_ENTRIES", "1");
  Zoltan_Set_Param(zz, "NUM_LID_ENTRIES", "1");
  Zoltan_Set_Param(zz, "OBJ_WEIGHT_DIM", in.weight ? "1" : "0");
  Zoltan_Set_Param(zz, "IMBALANCE_TOL", "1.02");
  Zoltan_Set_Num_Obj_Fn(zz, objectCount, &in);
  Zoltan_Set_Obj_List_Fn(zz, objectList, &in);
  Zoltan_Set_Num_Geom_Fn(zz, geometryDimension, &in);
  Zoltan_Set_Geom_Multi_Fn(zz, geometry, &in);
  int changes = 0, gidEntries = 0, lidEntries = 0, nImport = 0, nExport = 0;
  ZOLTAN_ID_PTR importGid = nullptr, importLid = nullptr, exportGid = nullptr, exportLid = nullptr;
  int *importProc = nullptr, *importPart = nullptr, *exportProc = nullptr, *exportPart = nullptr;
  check(Zoltan_LB_Partition(zz, &changes, &gidEntries, &lidEntries, &nImport, &importGid,
                            &importLid, &importProc, &importPart, &nExport, &exportGid, &exportLid,
                            &exportProc, &exportPart),
        "Zoltan_LB_Partition");
  Zoltan_LB_Free_Part(&importGid, &importLid, &importProc, &importPart);
  Zoltan_LB_Free_Part(&exportGid, &exportLid, &exportProc, &exportPart);
#else
  (void)given;
#endif
}

Decomposition::~Decomposition() {
#ifdef PECM_WITH_MPI
  if (zoltan_) {
    auto* zz = static_cast<Zoltan_Struct*>(zoltan_);
    Zoltan_Destroy(&zz);
  }
#endif
}

int Decomposition::owner(const double* p) const {
#ifdef PECM_WITH_MPI
  if (!zoltan_) return 0;
  double q[3] = {0.0, 0.0, 0.0};
  for (int d = 0; d < dimension_; ++d) q[d] = p[d];
  int rank = 0, part = 0;
  check(Zoltan_LB_Point_PP_Assign(static_cast<Zoltan_Struct*>(zoltan_), q, &rank, &part),
        "Zoltan_LB_Point_PP_Assign");
  return rank;
#else
  (void)p;
  return 0;
#endif
}

}  // namespace pecm
