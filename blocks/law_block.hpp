// The step-loop methods of a std block whose steps are laws (superblock/sdk/codegen.hpp): T's
// member templates outputLaw(L&) and, when it has them, updateLaw(L&) and derivativesLaw(L&), run
// with the Interpreter when interpreted and written by accelerator mode. A T with `bool inlined()
// const` is written only when that holds, and overrides the interpreted methods for the rest.
#pragma once

#include "superblock/sdk.hpp"

namespace superblock::stdblocks {

template <class T>
class LawBlock : public Block, public GeneratesCode {
 public:
  bool writeCode(Method m, CodeWriter& w) override {
    T& b = self();
    if constexpr (requires { b.inlined(); })
      if (!b.inlined()) return false;
    switch (m) {
      case Method::Output: b.outputLaw(w); return true;
      case Method::Update:
        if constexpr (requires { b.updateLaw(w); }) return b.updateLaw(w), true;
        return false;
      case Method::Derivatives:
        if constexpr (requires { b.derivativesLaw(w); }) return b.derivativesLaw(w), true;
        return false;
    }
    return false;
  }
  void output(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    self().outputLaw(l);
  }
  void update(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    if constexpr (requires(T& b) { b.updateLaw(l); }) self().updateLaw(l);
  }
  void derivatives(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    if constexpr (requires(T& b) { b.derivativesLaw(l); }) self().derivativesLaw(l);
  }

 private:
  T& self() { return static_cast<T&>(*this); }
};

}  // namespace superblock::stdblocks
