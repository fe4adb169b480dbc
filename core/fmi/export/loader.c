/* The binary of an exported FMU, binaries/<platform>/<modelIdentifier>.so: links nothing but the
 * C library, so that it loads in any process. On the first FMI call it finds its own folder
 * (dladdr), reads <modelIdentifier>/manifest.txt there (the bundled libraries, dependencies
 * before their dependents, the FMU runtime last), dlopens each by absolute path, and forwards
 * every FMI 2 and FMI 3 function to the runtime. RUNPATH is not transitive (Qt's own
 * dependencies would be searched in the system folders), but a library already loaded is found by
 * its SONAME: loaded leaf first, every DT_NEEDED of the next one is already there.
 *
 * A library whose SONAME the process has loaded already (an importer that is itself Superblock)
 * is not loaded twice: the process's copy serves. The bundle folder and every file in it must be
 * owned by this user (or root) and not writable by group or others (the cache rule of
 * core/cache/private_dir.hpp), else no library is loaded and instantiation fails. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define SUPERBLOCK_FMI2_DECLARE_FUNCTIONS
#define SUPERBLOCK_FMI3_DECLARE_FUNCTIONS
#include "superblock/fmi/fmi2.h"
#include "superblock/fmi/fmi3.h"

enum { kMaxEntries = 512, kMaxLine = 256, kMaxManifest = 64 * 1024 };

static pthread_once_t once = PTHREAD_ONCE_INIT;
static void* runtime = NULL;
static char failure[2048] = "";

static int privateEntry(const char* path, int want_dir) {
  struct stat st;
  if (lstat(path, &st) != 0) {
    snprintf(failure, sizeof failure, "%s: %s", path, strerror(errno));
    return 0;
  }
  const int kind_ok = want_dir ? S_ISDIR(st.st_mode) : S_ISREG(st.st_mode);
  if (!kind_ok || (st.st_uid != geteuid() && st.st_uid != 0) || (st.st_mode & (S_IWGRP | S_IWOTH))) {
    snprintf(failure, sizeof failure,
             "%s: not a %s owned by this user and writable by no one else; the FMU's libraries are not loaded",
             path, want_dir ? "folder" : "regular file");
    return 0;
  }
  return 1;
}

static void load(void) {
  Dl_info self;
  if (!dladdr((void*)&load, &self) || !self.dli_fname) {
    snprintf(failure, sizeof failure, "cannot find the FMU binary's own path (dladdr)");
    return;
  }
  char bundle[4096];
  const char* slash = strrchr(self.dli_fname, '/');
  const char* base = slash ? slash + 1 : self.dli_fname;
  const char* dot = strstr(base, ".so");
  const int dir_len = slash ? (int)(slash - self.dli_fname) : 1;
  const int base_len = dot ? (int)(dot - base) : (int)strlen(base);
  if (snprintf(bundle, sizeof bundle, "%.*s/%.*s", dir_len, slash ? self.dli_fname : ".", base_len, base) >=
      (int)sizeof bundle) {
    snprintf(failure, sizeof failure, "the FMU's path is too long");
    return;
  }
  if (!privateEntry(bundle, 1)) return;
  char path[4096 + kMaxLine + 2];
  snprintf(path, sizeof path, "%s/manifest.txt", bundle);
  if (!privateEntry(path, 0)) return;
  FILE* f = fopen(path, "re");
  if (!f) {
    snprintf(failure, sizeof failure, "%s: %s", path, strerror(errno));
    return;
  }
  static char text[kMaxManifest + 1];
  const size_t n = fread(text, 1, sizeof text, f);
  fclose(f);
  if (n > kMaxManifest) {
    snprintf(failure, sizeof failure, "%s: larger than %d bytes", path, kMaxManifest);
    return;
  }
  text[n] = '\0';
  void* last = NULL;
  int entries = 0;
  for (char* line = text; *line;) {
    char* end = strchr(line, '\n');
    if (end) *end = '\0';
    const size_t len = strlen(line);
    if (len > 0) {
      if (++entries > kMaxEntries || len >= kMaxLine || strchr(line, '/') || line[0] == '.') {
        snprintf(failure, sizeof failure, "%s: entry %d is not a plain file name (or too many entries)", path, entries);
        return;
      }
      snprintf(path, sizeof path, "%s/%s", bundle, line);
      if (!privateEntry(path, 0)) return;
      const int is_last = !end || end[1] == '\0';
      void* h = is_last ? NULL : dlopen(line, RTLD_NOW | RTLD_NOLOAD);
      if (!h) h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
      if (!h) {
        snprintf(failure, sizeof failure, "cannot load %s: %s", path, dlerror());
        return;
      }
      last = h;
    }
    if (!end) break;
    line = end + 1;
  }
  if (!last) snprintf(failure, sizeof failure, "%s/manifest.txt names no library", bundle);
  runtime = last;
}

static void* resolve(const char* name) {
  pthread_once(&once, load);
  return runtime ? dlsym(runtime, name) : NULL;
}

/* The reason the libraries could not be loaded, for the instantiate functions' log message. */
static const char* why(void) { return failure[0] ? failure : "the FMU runtime does not define this function"; }

#define FORWARD(ret, fail, name, params, args)                  \
  ret name params {                                             \
    static name##TYPE* fn = NULL;                               \
    if (!fn) fn = (name##TYPE*)resolve(#name);                  \
    if (!fn) return fail;                                       \
    return fn args;                                             \
  }

/* ---- FMI 3 ---- */
const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
  fmi3InstantiateCoSimulationTYPE* fn = (fmi3InstantiateCoSimulationTYPE*)resolve("fmi3InstantiateCoSimulation");
  if (!fn) {
    if (logMessage) logMessage(instanceEnvironment, fmi3Fatal, "logStatusFatal", why());
    return NULL;
  }
  return fn(instanceName, instantiationToken, resourcePath, visible, loggingOn, eventModeUsed, earlyReturnAllowed,
            requiredIntermediateVariables, nRequiredIntermediateVariables, instanceEnvironment, logMessage,
            intermediateUpdate);
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
  (void)instanceName, (void)instantiationToken, (void)resourcePath, (void)visible, (void)loggingOn;
  if (logMessage)
    logMessage(instanceEnvironment, fmi3Error, "logStatusError", "a Superblock FMU offers co-simulation only");
  return NULL;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible,
                                               fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption) {
  (void)instanceName, (void)instantiationToken, (void)resourcePath, (void)visible, (void)loggingOn;
  (void)clockUpdate, (void)lockPreemption, (void)unlockPreemption;
  if (logMessage)
    logMessage(instanceEnvironment, fmi3Error, "logStatusError", "a Superblock FMU offers co-simulation only");
  return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) {
  fmi3FreeInstanceTYPE* fn = (fmi3FreeInstanceTYPE*)resolve("fmi3FreeInstance");
  if (fn) fn(instance);
}

#define VR const fmi3ValueReference vr[], size_t nvr
#define GET3(T) FORWARD(fmi3Status, fmi3Error, fmi3Get##T, (fmi3Instance c, VR, fmi3##T v[], size_t nv), (c, vr, nvr, v, nv))
#define SET3(T) \
  FORWARD(fmi3Status, fmi3Error, fmi3Set##T, (fmi3Instance c, VR, const fmi3##T v[], size_t nv), (c, vr, nvr, v, nv))
GET3(Float32) GET3(Float64) GET3(Int8) GET3(UInt8) GET3(Int16) GET3(UInt16) GET3(Int32) GET3(UInt32) GET3(Int64)
GET3(UInt64) GET3(Boolean) GET3(String)
SET3(Float32) SET3(Float64) SET3(Int8) SET3(UInt8) SET3(Int16) SET3(UInt16) SET3(Int32) SET3(UInt32) SET3(Int64)
SET3(UInt64) SET3(Boolean) SET3(String)

FORWARD(fmi3Status, fmi3Error, fmi3SetDebugLogging,
        (fmi3Instance c, fmi3Boolean on, size_t n, const fmi3String categories[]), (c, on, n, categories))
FORWARD(fmi3Status, fmi3Error, fmi3EnterInitializationMode,
        (fmi3Instance c, fmi3Boolean tolDef, fmi3Float64 tol, fmi3Float64 start, fmi3Boolean stopDef, fmi3Float64 stop),
        (c, tolDef, tol, start, stopDef, stop))
FORWARD(fmi3Status, fmi3Error, fmi3ExitInitializationMode, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3EnterEventMode, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3Terminate, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3Reset, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3GetBinary, (fmi3Instance c, VR, size_t sizes[], fmi3Binary v[], size_t nv),
        (c, vr, nvr, sizes, v, nv))
FORWARD(fmi3Status, fmi3Error, fmi3SetBinary,
        (fmi3Instance c, VR, const size_t sizes[], const fmi3Binary v[], size_t nv), (c, vr, nvr, sizes, v, nv))
FORWARD(fmi3Status, fmi3Error, fmi3GetClock, (fmi3Instance c, VR, fmi3Clock v[]), (c, vr, nvr, v))
FORWARD(fmi3Status, fmi3Error, fmi3SetClock, (fmi3Instance c, VR, const fmi3Clock v[]), (c, vr, nvr, v))
FORWARD(fmi3Status, fmi3Error, fmi3GetNumberOfVariableDependencies,
        (fmi3Instance c, fmi3ValueReference r, size_t* n), (c, r, n))
FORWARD(fmi3Status, fmi3Error, fmi3GetVariableDependencies,
        (fmi3Instance c, fmi3ValueReference d, size_t ed[], fmi3ValueReference ind[], size_t ei[],
         fmi3DependencyKind k[], size_t n),
        (c, d, ed, ind, ei, k, n))
FORWARD(fmi3Status, fmi3Error, fmi3GetFMUState, (fmi3Instance c, fmi3FMUState* s), (c, s))
FORWARD(fmi3Status, fmi3Error, fmi3SetFMUState, (fmi3Instance c, fmi3FMUState s), (c, s))
FORWARD(fmi3Status, fmi3Error, fmi3FreeFMUState, (fmi3Instance c, fmi3FMUState* s), (c, s))
FORWARD(fmi3Status, fmi3Error, fmi3SerializedFMUStateSize, (fmi3Instance c, fmi3FMUState s, size_t* n), (c, s, n))
FORWARD(fmi3Status, fmi3Error, fmi3SerializeFMUState, (fmi3Instance c, fmi3FMUState s, fmi3Byte b[], size_t n),
        (c, s, b, n))
FORWARD(fmi3Status, fmi3Error, fmi3DeserializeFMUState,
        (fmi3Instance c, const fmi3Byte b[], size_t n, fmi3FMUState* s), (c, b, n, s))
FORWARD(fmi3Status, fmi3Error, fmi3GetDirectionalDerivative,
        (fmi3Instance c, const fmi3ValueReference u[], size_t nu, const fmi3ValueReference k[], size_t nk,
         const fmi3Float64 seed[], size_t ns, fmi3Float64 sens[], size_t nsens),
        (c, u, nu, k, nk, seed, ns, sens, nsens))
FORWARD(fmi3Status, fmi3Error, fmi3GetAdjointDerivative,
        (fmi3Instance c, const fmi3ValueReference u[], size_t nu, const fmi3ValueReference k[], size_t nk,
         const fmi3Float64 seed[], size_t ns, fmi3Float64 sens[], size_t nsens),
        (c, u, nu, k, nk, seed, ns, sens, nsens))
FORWARD(fmi3Status, fmi3Error, fmi3EnterConfigurationMode, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3ExitConfigurationMode, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3GetIntervalDecimal,
        (fmi3Instance c, VR, fmi3Float64 i[], fmi3IntervalQualifier q[]), (c, vr, nvr, i, q))
FORWARD(fmi3Status, fmi3Error, fmi3GetIntervalFraction,
        (fmi3Instance c, VR, fmi3UInt64 k[], fmi3UInt64 r[], fmi3IntervalQualifier q[]), (c, vr, nvr, k, r, q))
FORWARD(fmi3Status, fmi3Error, fmi3GetShiftDecimal, (fmi3Instance c, VR, fmi3Float64 s[]), (c, vr, nvr, s))
FORWARD(fmi3Status, fmi3Error, fmi3GetShiftFraction, (fmi3Instance c, VR, fmi3UInt64 k[], fmi3UInt64 r[]),
        (c, vr, nvr, k, r))
FORWARD(fmi3Status, fmi3Error, fmi3SetIntervalDecimal, (fmi3Instance c, VR, const fmi3Float64 i[]), (c, vr, nvr, i))
FORWARD(fmi3Status, fmi3Error, fmi3SetIntervalFraction,
        (fmi3Instance c, VR, const fmi3UInt64 k[], const fmi3UInt64 r[]), (c, vr, nvr, k, r))
FORWARD(fmi3Status, fmi3Error, fmi3SetShiftDecimal, (fmi3Instance c, VR, const fmi3Float64 s[]), (c, vr, nvr, s))
FORWARD(fmi3Status, fmi3Error, fmi3SetShiftFraction,
        (fmi3Instance c, VR, const fmi3UInt64 k[], const fmi3UInt64 r[]), (c, vr, nvr, k, r))
FORWARD(fmi3Status, fmi3Error, fmi3EvaluateDiscreteStates, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3UpdateDiscreteStates,
        (fmi3Instance c, fmi3Boolean* a, fmi3Boolean* b, fmi3Boolean* d, fmi3Boolean* e, fmi3Boolean* f,
         fmi3Float64* t),
        (c, a, b, d, e, f, t))
FORWARD(fmi3Status, fmi3Error, fmi3EnterContinuousTimeMode, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3CompletedIntegratorStep,
        (fmi3Instance c, fmi3Boolean no, fmi3Boolean* e, fmi3Boolean* t), (c, no, e, t))
FORWARD(fmi3Status, fmi3Error, fmi3SetTime, (fmi3Instance c, fmi3Float64 t), (c, t))
FORWARD(fmi3Status, fmi3Error, fmi3SetContinuousStates, (fmi3Instance c, const fmi3Float64 x[], size_t n), (c, x, n))
FORWARD(fmi3Status, fmi3Error, fmi3GetContinuousStateDerivatives, (fmi3Instance c, fmi3Float64 x[], size_t n),
        (c, x, n))
FORWARD(fmi3Status, fmi3Error, fmi3GetEventIndicators, (fmi3Instance c, fmi3Float64 x[], size_t n), (c, x, n))
FORWARD(fmi3Status, fmi3Error, fmi3GetContinuousStates, (fmi3Instance c, fmi3Float64 x[], size_t n), (c, x, n))
FORWARD(fmi3Status, fmi3Error, fmi3GetNominalsOfContinuousStates, (fmi3Instance c, fmi3Float64 x[], size_t n),
        (c, x, n))
FORWARD(fmi3Status, fmi3Error, fmi3GetNumberOfEventIndicators, (fmi3Instance c, size_t* n), (c, n))
FORWARD(fmi3Status, fmi3Error, fmi3GetNumberOfContinuousStates, (fmi3Instance c, size_t* n), (c, n))
FORWARD(fmi3Status, fmi3Error, fmi3EnterStepMode, (fmi3Instance c), (c))
FORWARD(fmi3Status, fmi3Error, fmi3GetOutputDerivatives,
        (fmi3Instance c, VR, const fmi3Int32 o[], fmi3Float64 v[], size_t nv), (c, vr, nvr, o, v, nv))
FORWARD(fmi3Status, fmi3Error, fmi3DoStep,
        (fmi3Instance c, fmi3Float64 t, fmi3Float64 h, fmi3Boolean no, fmi3Boolean* ev, fmi3Boolean* term,
         fmi3Boolean* early, fmi3Float64* last),
        (c, t, h, no, ev, term, early, last))
FORWARD(fmi3Status, fmi3Error, fmi3ActivateModelPartition, (fmi3Instance c, fmi3ValueReference r, fmi3Float64 t),
        (c, r, t))
#undef VR

/* ---- FMI 2 ---- */
const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
  fmi2InstantiateTYPE* fn = (fmi2InstantiateTYPE*)resolve("fmi2Instantiate");
  if (!fn) {
    if (functions && functions->logger)
      functions->logger(functions->componentEnvironment, instanceName, fmi2Fatal, "logStatusFatal", "%s", why());
    return NULL;
  }
  return fn(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible, loggingOn);
}

void fmi2FreeInstance(fmi2Component c) {
  fmi2FreeInstanceTYPE* fn = (fmi2FreeInstanceTYPE*)resolve("fmi2FreeInstance");
  if (fn) fn(c);
}

#define VR const fmi2ValueReference vr[], size_t nvr
#define GET2(T) FORWARD(fmi2Status, fmi2Error, fmi2Get##T, (fmi2Component c, VR, fmi2##T v[]), (c, vr, nvr, v))
#define SET2(T) FORWARD(fmi2Status, fmi2Error, fmi2Set##T, (fmi2Component c, VR, const fmi2##T v[]), (c, vr, nvr, v))
GET2(Real) GET2(Integer) GET2(Boolean) GET2(String)
SET2(Real) SET2(Integer) SET2(Boolean) SET2(String)

FORWARD(fmi2Status, fmi2Error, fmi2SetDebugLogging,
        (fmi2Component c, fmi2Boolean on, size_t n, const fmi2String categories[]), (c, on, n, categories))
FORWARD(fmi2Status, fmi2Error, fmi2SetupExperiment,
        (fmi2Component c, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start, fmi2Boolean stopDef, fmi2Real stop),
        (c, tolDef, tol, start, stopDef, stop))
FORWARD(fmi2Status, fmi2Error, fmi2EnterInitializationMode, (fmi2Component c), (c))
FORWARD(fmi2Status, fmi2Error, fmi2ExitInitializationMode, (fmi2Component c), (c))
FORWARD(fmi2Status, fmi2Error, fmi2Terminate, (fmi2Component c), (c))
FORWARD(fmi2Status, fmi2Error, fmi2Reset, (fmi2Component c), (c))
FORWARD(fmi2Status, fmi2Error, fmi2GetFMUstate, (fmi2Component c, fmi2FMUstate* s), (c, s))
FORWARD(fmi2Status, fmi2Error, fmi2SetFMUstate, (fmi2Component c, fmi2FMUstate s), (c, s))
FORWARD(fmi2Status, fmi2Error, fmi2FreeFMUstate, (fmi2Component c, fmi2FMUstate* s), (c, s))
FORWARD(fmi2Status, fmi2Error, fmi2SerializedFMUstateSize, (fmi2Component c, fmi2FMUstate s, size_t* n), (c, s, n))
FORWARD(fmi2Status, fmi2Error, fmi2SerializeFMUstate, (fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n),
        (c, s, b, n))
FORWARD(fmi2Status, fmi2Error, fmi2DeSerializeFMUstate,
        (fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate* s), (c, b, n, s))
FORWARD(fmi2Status, fmi2Error, fmi2GetDirectionalDerivative,
        (fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference k[], size_t nk,
         const fmi2Real dk[], fmi2Real du[]),
        (c, u, nu, k, nk, dk, du))
FORWARD(fmi2Status, fmi2Error, fmi2EnterEventMode, (fmi2Component c), (c))
FORWARD(fmi2Status, fmi2Error, fmi2NewDiscreteStates, (fmi2Component c, fmi2EventInfo* e), (c, e))
FORWARD(fmi2Status, fmi2Error, fmi2EnterContinuousTimeMode, (fmi2Component c), (c))
FORWARD(fmi2Status, fmi2Error, fmi2CompletedIntegratorStep,
        (fmi2Component c, fmi2Boolean no, fmi2Boolean* e, fmi2Boolean* t), (c, no, e, t))
FORWARD(fmi2Status, fmi2Error, fmi2SetTime, (fmi2Component c, fmi2Real t), (c, t))
FORWARD(fmi2Status, fmi2Error, fmi2SetContinuousStates, (fmi2Component c, const fmi2Real x[], size_t n), (c, x, n))
FORWARD(fmi2Status, fmi2Error, fmi2GetDerivatives, (fmi2Component c, fmi2Real x[], size_t n), (c, x, n))
FORWARD(fmi2Status, fmi2Error, fmi2GetEventIndicators, (fmi2Component c, fmi2Real x[], size_t n), (c, x, n))
FORWARD(fmi2Status, fmi2Error, fmi2GetContinuousStates, (fmi2Component c, fmi2Real x[], size_t n), (c, x, n))
FORWARD(fmi2Status, fmi2Error, fmi2GetNominalsOfContinuousStates, (fmi2Component c, fmi2Real x[], size_t n),
        (c, x, n))
FORWARD(fmi2Status, fmi2Error, fmi2SetRealInputDerivatives,
        (fmi2Component c, VR, const fmi2Integer o[], const fmi2Real v[]), (c, vr, nvr, o, v))
FORWARD(fmi2Status, fmi2Error, fmi2GetRealOutputDerivatives,
        (fmi2Component c, VR, const fmi2Integer o[], fmi2Real v[]), (c, vr, nvr, o, v))
FORWARD(fmi2Status, fmi2Error, fmi2DoStep, (fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no), (c, t, h, no))
FORWARD(fmi2Status, fmi2Error, fmi2CancelStep, (fmi2Component c), (c))
FORWARD(fmi2Status, fmi2Error, fmi2GetStatus, (fmi2Component c, const fmi2StatusKind s, fmi2Status* v), (c, s, v))
FORWARD(fmi2Status, fmi2Error, fmi2GetRealStatus, (fmi2Component c, const fmi2StatusKind s, fmi2Real* v), (c, s, v))
FORWARD(fmi2Status, fmi2Error, fmi2GetIntegerStatus, (fmi2Component c, const fmi2StatusKind s, fmi2Integer* v),
        (c, s, v))
FORWARD(fmi2Status, fmi2Error, fmi2GetBooleanStatus, (fmi2Component c, const fmi2StatusKind s, fmi2Boolean* v),
        (c, s, v))
FORWARD(fmi2Status, fmi2Error, fmi2GetStringStatus, (fmi2Component c, const fmi2StatusKind s, fmi2String* v),
        (c, s, v))
#undef VR
