// One step law per block, for both modes. A block that accelerator mode may inline (accelerate(),
// host/engine.hpp) keeps each law in an inline kernel: a function in one of its plugin's kernel
// headers (the KERNELS of superblock_add_plugin: plain C++, standard headers only). It calls the
// kernel from a member template that runs both ways:
//
//   template <class L> void law(L& l) {  // y = K u
//     l.call(SUPERBLOCK_KERNEL(sbstd::gain), l.number(k_), l.inputs(0), l.outputs(0), l.constant(n_));
//   }
//   void output(const StepContext& ctx) override { Interpreter l(*this, ctx); law(l); }
//   bool writeCode(Method m, CodeWriter& w) override { return m == Method::Output && (law(w), true); }
//
// Interpreter calls the kernel directly (the compiler inlines it); CodeWriter writes the same call
// into the accelerated plan, whose source holds the kernel headers, so both modes run the same
// statements and give the same bits (the plan is compiled with -O2 -ffp-contract=off, as the
// plugins are). Branches on members and sizes in the law are taken once, when the plan is written;
// the numbers passed to number() and numbers() and the members passed to field() must be the ones
// every later initialize() leaves, since the plan outlives one run.
//
// Call order: accelerate() calls initialize() on every block, then writeCode() once per method and
// mode (never in the step loop).
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "superblock/sdk/block.hpp"

namespace superblock {

// A kernel: an inline function and its qualified name, from SUPERBLOCK_KERNEL(ns::fn) (a template
// with its arguments: SUPERBLOCK_KERNEL(ns::fn<2, 1>)).
template <class F, F fn>
struct Kernel {
  const char* name;
};
#define SUPERBLOCK_KERNEL(...) ::superblock::Kernel<decltype(&__VA_ARGS__), &__VA_ARGS__>{#__VA_ARGS__}

namespace codegen {

// What a kernel parameter takes.
enum class Arg { Value, Ref, ConstPtr, Ptr, Integer, Integers, Pointers, LongRef, IntRef, BoolRef };

template <class P>
constexpr Arg argOf() {
  using V = std::remove_cv_t<std::remove_reference_t<P>>;
  if constexpr (std::is_same_v<P, double&>) return Arg::Ref;
  else if constexpr (std::is_same_v<P, long&>) return Arg::LongRef;
  else if constexpr (std::is_same_v<P, int&>) return Arg::IntRef;
  else if constexpr (std::is_same_v<P, bool&>) return Arg::BoolRef;
  else if constexpr (std::is_same_v<P, const double*>) return Arg::ConstPtr;
  else if constexpr (std::is_same_v<P, double*>) return Arg::Ptr;
  else if constexpr (std::is_same_v<P, const long*>) return Arg::Integers;
  else if constexpr (std::is_same_v<P, const double* const*>) return Arg::Pointers;
  else if constexpr (std::is_same_v<V, double>) return Arg::Value;
  else if constexpr (std::is_integral_v<V>) return Arg::Integer;
  else static_assert(sizeof(P) == 0, "a kernel takes double, an integer, double&, long&, int&, bool&, const double*, double*, const long* or const double* const*");
}

// An argument of a written call (the code writer renders it; a block never sees its text).
struct Expr {
  Arg kind = Arg::Value;
  std::string code;
  std::string before, after;  // statements around the call (gathering, scattering elements)
};

template <class R, class... P>
std::vector<Arg> params(R (*)(P...)) {
  return {argOf<P>()...};
}
template <class R, class... P>
constexpr bool returnsValue(R (*)(P...)) {
  return !std::is_void_v<R>;
}
template <class R, class... P>
constexpr std::size_t arity(R (*)(P...)) {
  return sizeof...(P);
}

}  // namespace codegen

// What the accelerated plan is written with (implemented by the accelerator).
class CodeWriter {
 public:
  using Expr = codegen::Expr;
  virtual ~CodeWriter();

  // ---- arguments: the storage bound to the block, and its numbers ----
  virtual Expr number(double value) = 0;             // a double the block holds (a gain, a limit)
  virtual Expr numbers(const double* values, int n) = 0;  // const double*, n of them
  virtual Expr constant(long value) = 0;             // an integer fixed by the structure (a size)
  virtual Expr constants(const long* values, int n) = 0;  // const long*, n of them
  virtual Expr input(int port, int element) = 0;     // double
  virtual Expr inputs(int port) = 0;                 // const double*, the port's elements
  virtual Expr inputPointers() = 0;                  // const double* const*, one per input port
  virtual Expr output(int port, int element) = 0;    // double&
  virtual Expr outputs(int port) = 0;                // double*
  virtual Expr state(int element) = 0;               // double&
  virtual Expr states() = 0;                         // double*, the continuous states
  virtual Expr derivatives() = 0;                    // double*, their derivatives (derivatives() only)
  virtual Expr dstate(int element) = 0;              // double&, a discrete state
  virtual Expr dstates() = 0;                        // double*
  virtual Expr time() = 0;                           // double
  virtual Expr tick() = 0;                           // long
  virtual bool major() const = 0;  // the code is for a major step (output() at ctx.major)
  // A member the kernel reads or writes (a counter, a flag): long&, int&, bool& or double&.
  template <class M>
  Expr field(M& member) {
    static_assert(std::is_same_v<M, double> || std::is_same_v<M, long> || std::is_same_v<M, int> ||
                  std::is_same_v<M, bool>, "field() takes a double, long, int or bool member");
    return fieldOf(&member, std::is_same_v<M, double> ? codegen::Arg::Ref
                            : std::is_same_v<M, long> ? codegen::Arg::LongRef
                            : std::is_same_v<M, int>  ? codegen::Arg::IntRef
                                                      : codegen::Arg::BoolRef);
  }

  // ---- statements ----
  template <class F, F fn, class... A>
  void call(Kernel<F, fn> k, A&&... args) {
    static_assert(sizeof...(A) == codegen::arity(fn), "one argument per kernel parameter");
    write(nullptr, k.name, codegen::params(fn), {Expr(std::forward<A>(args))...}, false);
  }
  // dst = fn(args...)
  template <class F, F fn, class... A>
  void assign(Expr dst, Kernel<F, fn> k, A&&... args) {
    static_assert(codegen::returnsValue(fn), "assign() needs a kernel that returns its value");
    static_assert(sizeof...(A) == codegen::arity(fn), "one argument per kernel parameter");
    write(&dst, k.name, codegen::params(fn), {Expr(std::forward<A>(args))...}, false);
  }
  // Instead of statements: the block's own method (the one being written), called through its
  // virtual function when the kernel's bool result holds, for a block that can tell cheaply when a
  // call would change nothing. Nothing else may be written with it.
  template <class F, F fn, class... A>
  void callSelfWhen(Kernel<F, fn> k, A&&... args) {
    static_assert(sizeof...(A) == codegen::arity(fn), "one argument per kernel parameter");
    write(nullptr, k.name, codegen::params(fn), {Expr(std::forward<A>(args))...}, true);
  }

 protected:
  virtual Expr fieldOf(void* member, codegen::Arg kind) = 0;
  // One kernel call; its arguments checked against the kernel's parameters.
  virtual void write(const Expr* dst, const char* kernel, const std::vector<codegen::Arg>& params,
                     std::vector<Expr> args, bool self_when) = 0;
};

// The interpreted side of a law: each call runs the kernel on the block's bound storage.
class Interpreter {
 public:
  Interpreter(Block& block, const StepContext& ctx) : b_(block), ctx_(ctx) {}

  double number(double v) const { return v; }
  const double* numbers(const double* v, int) const { return v; }
  long constant(long v) const { return v; }
  const long* constants(const long* v, int) const { return v; }
  double input(int port, int k) const { return b_.in_ptr_[port][k]; }
  const double* inputs(int port) const { return b_.in_ptr_[port]; }
  const double* const* inputPointers() const { return b_.in_ptr_.data(); }
  double& output(int port, int k) { return b_.out_ptr_[port][k]; }
  double* outputs(int port) { return b_.out_ptr_[port]; }
  double& state(int k) { return b_.x_[k]; }
  double* states() { return b_.x_; }
  double* derivatives() { return b_.dx_; }
  double& dstate(int k) { return b_.xd_[k]; }
  double* dstates() { return b_.xd_; }
  double time() const { return ctx_.t; }
  long tick() const { return ctx_.tick; }
  bool major() const { return ctx_.major; }
  template <class M>
  M& field(M& member) const {
    return member;
  }

  template <class F, F fn, class... A>
  void call(Kernel<F, fn>, A&&... args) const {
    fn(std::forward<A>(args)...);
  }
  template <class D, class F, F fn, class... A>
  void assign(D&& dst, Kernel<F, fn>, A&&... args) const {
    dst = fn(std::forward<A>(args)...);
  }

 private:
  Block& b_;
  const StepContext& ctx_;
};

class GeneratesCode {
 public:
  enum class Method { Output, Update, Derivatives };
  virtual ~GeneratesCode();  // defined in libsuperblock: one type_info for engine and plugins
  // Writes `method` for this instance with `w` and returns true, or returns false (having written
  // nothing) to be called through the virtual method. Called after initialize(); for Output once
  // for major steps and once for solver stages (w.major()).
  virtual bool writeCode(Method method, CodeWriter& w) = 0;
};

}  // namespace superblock
