// Optional interface a block implements alongside Block to write its step-loop methods as C++
// statements, for the accelerated plan (accelerate(), engine.hpp): the engine then runs each pass
// (the major-step outputs, the updates, one solver stage) as one compiled function, with these
// statements inlined in plan order, instead of one virtual call per block. Like Simulink's
// accelerator mode; a block without the interface, or one that declines, is called through its
// virtual method from the generated code, so every plugin keeps working.
//
//   class Gain final : public superblock::Block, public superblock::GeneratesCode {
//     bool writeCode(Method m, CodeWriter& w) override {
//       if (m != Method::Output || !one_) return false;
//       w.line(w.out(0, 0) + " = " + w.number(k_) + " * " + w.in(0, 0) + ";");
//       return true;
//     }
//   };
//
// Call order: accelerate() calls initialize() on every block, then writeCode() once per method
// (never in the step loop). The statements must do exactly what the method does at every call of
// the run, operation for operation in the same order: the generated code is compiled with the
// same compiler, -O2 and -ffp-contract=off, so the same operations give the same bits, and
// tests/perf compares accelerated runs with interpreted ones bit for bit. Numbers passed to
// number() and members passed to field() must be the ones every later initialize() leaves (a
// parameter, a limit, a flag the block keeps), since the plan outlives one run.
#pragma once

#include <string>

namespace superblock {

class CodeWriter {
 public:
  virtual ~CodeWriter();

  // Expressions for the storage bound to the block, valid inside its statements: an input
  // element (a const double), an output element, a continuous state and its derivative, a
  // discrete state (doubles that may be assigned).
  virtual std::string in(int port, int element) const = 0;
  virtual std::string out(int port, int element) const = 0;
  virtual std::string x(int element) const = 0;
  virtual std::string dx(int element) const = 0;
  virtual std::string xd(int element) const = 0;
  // The time (a double) and the major-step index (a long) of the call, and whether the statements
  // are for a major step (output() at ctx.major) or a solver stage.
  virtual std::string time() const = 0;
  virtual std::string tick() const = 0;
  virtual bool major() const = 0;
  // A value the block holds (a gain, a limit): an exact literal (the default, which lets the
  // compiler fold 1 * u and -1 * u), or with AccelerateOptions::inline_numbers off an entry of the
  // plan's table of numbers, so that sweep cases of one structure share one compiled plan.
  virtual std::string number(double value) = 0;
  // A member of the block that the statements read or write (a flag, a counter), as an lvalue of
  // type `ctype` ("double", "long", "bool", "int").
  virtual std::string field(void* member, const char* ctype) = 0;
  // A local name unique in the generated function, for temporaries ("v12").
  virtual std::string local() = 0;
  // Instead of statements: call the block's own method (the one being written) through its
  // virtual function when `condition` (a C++ bool expression) holds, for a block that can tell
  // cheaply when the call would change nothing. Nothing else may be written with it.
  virtual void callSelfWhen(const std::string& condition) = 0;
  // Appends one statement (or a block of them) to the function.
  virtual void line(const std::string& code) = 0;
};

class GeneratesCode {
 public:
  enum class Method { Output, Update, Derivatives };
  virtual ~GeneratesCode();  // defined in libsuperblock: one type_info for engine and plugins
  // Writes the statements of `method` for this instance with `w` and returns true, or returns
  // false (having written nothing) to be called through the virtual method. Called after
  // initialize(); for Output once for major steps and once for solver stages (w.major()).
  virtual bool writeCode(Method method, CodeWriter& w) = 0;
};

}  // namespace superblock
