#include "materials/Explosive.hpp"

#include <exception>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/catalog/Catalog.hpp"
#include "framework/core/Shape.hpp"

namespace pecm {

Explosive::Explosive(const SceneNode& node, const BuildContext& context)
    : SubstantialMatter(node, context), node_(node.table("detonation")) {
  if (startsEmpty()) {
    node.fail("class", "\"explosive\" needs a region: an explosive that starts empty never burns");
  }
  const int dim = context.dimension;
  bool scalar = false;
  if (dim == 1) {  // a number in 1D (the plane x = point), or an array of one
    try {
      point_ = {node_.number("point"), 0.0, 0.0};
      scalar = true;
    } catch (const InputError&) {
    }
  }
  if (!scalar) point_ = readPoint(node_, "point", dim);
  // A speed in m/s, or "chapman-jouguet": D_CJ of the products from the explosive's state.
  try {
    speed_ = node_.positive("speed");
  } catch (const InputError&) {
    const std::exception_ptr number = std::current_exception();
    std::string word;
    try {
      word = node_.string("speed");
    } catch (const InputError&) {
      std::rethrow_exception(number);  // not a string either: the number's message
    }
    if (word != "chapman-jouguet") {
      node_.fail("speed", "must be a speed in m/s or \"chapman-jouguet\" (got \"" + word + "\")");
    }
    speed_ = 0.0;
  }
  energy_ = node_.positive("energy", 0.0, /*allowZero=*/true);
  width_ = node_.positive("width", width_);
  time_ = node_.positive("time", 0.0, /*allowZero=*/true);
  products_ = node_.string("products");
  if (products_ == name()) {
    node_.fail("products", "names the explosive itself; name the matter it burns into");
  }
}

std::string Explosive::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << SubstantialMatter::describe() << "; detonation at (" << point_[0] << ", " << point_[1]
    << ", " << point_[2] << ") t=" << time_ << " D=" << speed_ << " q=" << energy_
    << " width=" << width_ << " h0 into '" << products_ << "'";
  return s.str();
}

}  // namespace pecm
