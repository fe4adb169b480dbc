// One error type for the whole engine, with a code and a location (file, JSON pointer, block path).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace superblock {

enum class ErrorCode {
  Json,              // syntax error in a JSON file
  Format,            // wrong or missing "format"
  MissingKey,        // a required key is absent
  UnknownKey,        // a key that the format does not define
  ParamKind,         // a parameter of the wrong kind or shape
  ParamValue,        // a parameter out of range or inconsistent with another
  Expression,        // muparser could not parse or evaluate an expression
  UnknownVariable,   // an expression or --set names an undefined variable
  UnknownBlockType,  // no plugin provides the type
  UnknownPort,       // a connection or log names a port the block does not have
  Connection,        // an input fed twice or not at all, an output used as input, ...
  Width,             // signal width mismatch or not inferable
  SampleTime,        // invalid sample time or rate ratio
  AlgebraicLoop,     // a cycle of direct feedthrough
  Include,           // missing or recursive superblock file
  Io,                // a file could not be read or written
  Plugin,            // plugin could not be loaded or is inconsistent
  Usage,             // bad command-line use
  Numerical,         // NaN or Inf in a signal during the run
  BlockFailure,      // a block threw during the run
  Accelerator,       // the accelerated plan could not be generated, compiled or loaded
  Fmu,               // an FMU that cannot be used: its archive, model description or binary
  Internal,          // a bug in Superblock
};

const char* toString(ErrorCode code);

// Where an error was found. Any field may be empty.
struct Location {
  std::string file;        // diagram file as given by the user
  std::string pointer;     // RFC 6901 JSON pointer into that file, e.g. /blocks/2/params/K
  std::string block_path;  // full path of the block, e.g. ctrl/intlim
  double time = -1.0;      // simulation time for run-time failures, <0 when not applicable
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, Location where, std::string message);

  ErrorCode code() const noexcept { return code_; }
  const Location& where() const noexcept { return where_; }
  // The message alone, without location prefix.
  const std::string& message() const noexcept { return message_; }
  // CLI exit code: 1 for failures while running (Numerical, BlockFailure), 2 for invalid input.
  int exitCode() const noexcept;
  // The input port of the block that a Width error is about (-1: none); the compiler adds the
  // block and port that feed it.
  int port() const noexcept { return port_; }
  void setPort(int input) noexcept { port_ = input; }

 private:
  ErrorCode code_;
  Location where_;
  std::string message_;
  int port_ = -1;
};

// Formats "file: pointer: block 'path': at t=..: message" (the text of Error::what()).
std::string formatError(const Location& where, const std::string& message);

// "; did you mean 'x'?" when one candidate is within a small edit distance, else "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace superblock
