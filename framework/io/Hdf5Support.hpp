#pragma once
// Internal helpers of the HDF5 reader and writer: error printing off while alive, and a check
// that turns a failed HDF5 call into an exception naming the file and the call.
#include <hdf5.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace pecm::io::detail {

// Suppresses HDF5's automatic error printing while alive; errors are reported by exceptions.
class ErrorPrintSilencer {
 public:
  ErrorPrintSilencer() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ErrorPrintSilencer(const ErrorPrintSilencer&) = delete;
  ErrorPrintSilencer& operator=(const ErrorPrintSilencer&) = delete;
  ~ErrorPrintSilencer() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

inline herr_t innermostError(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err != nullptr) {
    auto* text = static_cast<std::string*>(out);
    *text = std::string(err->func_name ? err->func_name : "?") + ": " +
            (err->desc ? err->desc : "unknown error");
  }
  return 0;
}

// Returns status unchanged, or throws naming the file and the HDF5 call if it signals failure.
template <class T>
T check(T status, const char* call, const std::filesystem::path& file) {
  if (status >= 0) return status;
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermostError, &detail);
  H5Eclear2(H5E_DEFAULT);
  std::string message = "HDF5 call " + std::string(call) + " failed for '" + file.string() + "'";
  if (!detail.empty()) message += " (" + detail + ")";
  throw std::runtime_error(message);
}

}  // namespace pecm::io::detail
