// What fmi2_instance.cpp and fmi3_instance.cpp share: the binary's handle, the conversions between
// the doubles of a ValueSet and the FMU's types, the resource location.
#pragma once

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "instance.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock::fmi::detail {

// dlopen'ed with RTLD_NOW | RTLD_LOCAL; closed by the destructor.
class Library {
 public:
  // fmu_name names the FMU in errors.
  Library(const std::string& path, const std::string& fmu_name);
  ~Library();
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  // The function `name`; Error(Fmu) naming the binary when it does not export it.
  void* symbol(const char* name) const;
  // The same, nullptr when absent (optional functions).
  void* optionalSymbol(const char* name) const;

 private:
  void* handle_ = nullptr;
  std::string path_, fmu_;
};

// Element e of a group's scratch buffer as T (the buffer holds 8 bytes per element).
template <class T>
T rawAt(const ValueSet::Group& g, std::size_t e) {
  T v;
  std::memcpy(&v, g.raw.data() + e * sizeof(T), sizeof(T));
  return v;
}
template <class T>
void setRaw(ValueSet::Group& g, std::size_t e, T v) {
  std::memcpy(g.raw.data() + e * sizeof(T), &v, sizeof(T));
}
template <class T>
T* rawData(ValueSet::Group& g) {
  return reinterpret_cast<T*>(g.raw.data());
}

// FMU values of type T -> doubles.
template <class T>
void toDoubles(const ValueSet::Group& g, double* out) {
  std::size_t e = 0;
  for (std::size_t k = 0; k < g.vrs.size(); ++k)
    for (std::size_t j = 0; j < g.count[k]; ++j, ++e) {
      if constexpr (std::is_same_v<T, bool>) out[g.first[k] + j] = rawAt<bool>(g, e) ? 1.0 : 0.0;
      else out[g.first[k] + j] = static_cast<double>(rawAt<T>(g, e));
    }
}

// doubles -> FMU values of type T: integers rounded to nearest, Booleans nonzero. Returns the index
// (into the doubles) of the first value T cannot hold, or -1.
template <class T>
long fromDoubles(ValueSet::Group& g, const double* in) {
  std::size_t e = 0;
  for (std::size_t k = 0; k < g.vrs.size(); ++k)
    for (std::size_t j = 0; j < g.count[k]; ++j, ++e) {
      const double v = in[g.first[k] + j];
      if constexpr (std::is_floating_point_v<T>) {
        setRaw<T>(g, e, static_cast<T>(v));
      } else if constexpr (std::is_same_v<T, bool>) {
        if (std::isnan(v)) return static_cast<long>(g.first[k] + j);
        setRaw<bool>(g, e, v != 0.0);
      } else {
        const double r = std::nearbyint(v);
        // The bounds as doubles: the upper one is exclusive (2^63 for int64).
        const double lo = static_cast<double>(std::numeric_limits<T>::min());
        const double hi = std::ldexp(1.0, std::numeric_limits<T>::digits);
        if (!(r >= lo && r < hi)) return static_cast<long>(g.first[k] + j);
        setRaw<T>(g, e, static_cast<T>(r));
      }
    }
  return -1;
}

// "file:///abs/path/resources/" (FMI 2's fmuResourceLocation), percent-encoding what a URI path
// may not hold.
std::string fileUri(const std::filesystem::path& dir);

const char* statusWord(int status);  // fmi2Status / fmi3Status as a word ("ok", "warning", ...)

// Error(BlockFailure) for a failed call in the step loop; Error(Fmu) before t=0 (`running` false).
[[noreturn]] void callFailed(const std::string& function, int status, bool running);

}  // namespace superblock::fmi::detail
