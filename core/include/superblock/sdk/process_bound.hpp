// Optional interface of a block whose instance may exist only once per process at a time (an FMU
// with canBeInstantiatedOnlyOncePerProcess="true": its binary keeps global state), implemented
// alongside Block. A second live instance in the same process is a located error when it is
// created (compile). A host that would run two models at once in one process (sweep --threads)
// asks the compiled model's blocks with dynamic_cast, before running, and runs the cases in
// separate processes instead. Never queried in the step loop.
#pragma once

#include <string>

namespace superblock {

class OncePerProcess {
 public:
  virtual ~OncePerProcess();  // defined in libsuperblock: one type_info for engine and plugins
  // Whether this instance is bound to one per process (an FMU block: the FMU's flag).
  virtual bool oncePerProcess() const = 0;
  // What it is bound by, for messages: e.g. "FMU 'models/x.fmu' (canBeInstantiatedOnlyOncePerProcess)".
  virtual std::string oncePerProcessReason() const = 0;
};

}  // namespace superblock
