#pragma once
// Matter, the root of the matter hierarchy (PECM principle 2): common algorithms are inherited
// from these classes, special ones are derived. SubstantialMatter has mass, particles of the
// shared cloud, an EOS and its own modularizing factors; VirtualMatter has no mass (rays,
// fields, radiation) and acts on substantial matter through sources.
#include <string>
#include <vector>

namespace pecm {

class Matter {
 public:
  Matter(std::string name, std::string className)
      : name_(std::move(name)), className_(std::move(className)) {}
  virtual ~Matter() = default;
  Matter(const Matter&) = delete;
  Matter& operator=(const Matter&) = delete;

  const std::string& name() const { return name_; }
  const std::string& className() const { return className_; }
  int id() const { return id_; }
  void setId(int id) { id_ = id; }

  virtual bool isSubstantial() const = 0;
  // One-line description with every parameter (written to the output file).
  virtual std::string describe() const = 0;
  // Names of the registered modules through which this matter acts beyond the method's
  // equations (a beam's deposition, an explosive's burn); none by default.
  virtual std::vector<std::string> sourceModules() const { return {}; }

 private:
  std::string name_;
  std::string className_;
  int id_ = -1;
};

}  // namespace pecm
