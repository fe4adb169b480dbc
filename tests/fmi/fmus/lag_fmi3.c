/* The test FMU's FMI 3.0 entry points (model exchange and co-simulation in one binary) over
 * lag_model.c. Compile definitions: LAG_TOKEN (the instantiationToken of its
 * modelDescription.xml), LAG_ONCE. */
#define SUPERBLOCK_FMI3_DECLARE_FUNCTIONS
#include "superblock/fmi/fmi3.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lag_model.h"

typedef struct {
  LagModel m;
  fmi3InterfaceType type;
  fmi3InstanceEnvironment env;
  fmi3LogMessageCallback log;
  bool logging;
  bool event_mode; /* model exchange: between fmi3EnterEventMode and fmi3EnterContinuousTimeMode */
} Instance;

#ifdef LAG_ONCE
static int g_live_instances = 0;
#endif

static void logf_(const Instance* c, fmi3Status status, const char* category, const char* fmt, ...) {
  if (!c->log) return;
  if (status == fmi3OK && !c->logging) return;
  char text[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
  c->log(c->env, status, category, text);
}

static fmi3Status fail(const Instance* c, const char* function, const char* why) {
  logf_(c, fmi3Error, "logStatusError", "%s: %s", function, why);
  return fmi3Error;
}

const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
  (void)nCategories;
  (void)categories;
  ((Instance*)instance)->logging = loggingOn;
  return fmi3OK;
}

static Instance* instantiate(fmi3InterfaceType type, fmi3String token, fmi3Boolean loggingOn,
                             fmi3InstanceEnvironment env, fmi3LogMessageCallback log) {
  Instance probe;
  memset(&probe, 0, sizeof probe);
  probe.env = env;
  probe.log = log;
  if (!token || strcmp(token, LAG_TOKEN) != 0) {
    fail(&probe, "fmi3Instantiate", "the instantiationToken is not this FMU's (expected " LAG_TOKEN ")");
    return NULL;
  }
#ifdef LAG_ONCE
  if (g_live_instances > 0) {
    fail(&probe, "fmi3Instantiate", "this FMU can be instantiated only once per process");
    return NULL;
  }
#endif
  Instance* c = (Instance*)calloc(1, sizeof(Instance));
  if (!c) return NULL;
  *c = probe;
  c->type = type;
  c->logging = loggingOn;
  lagInit(&c->m);
#ifdef LAG_ONCE
  ++g_live_instances;
#endif
  return c;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible,
                                          fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
  (void)instanceName;
  (void)resourcePath;
  (void)visible;
  return instantiate(fmi3ModelExchange, instantiationToken, loggingOn, instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
  (void)instanceName;
  (void)resourcePath;
  (void)visible;
  (void)earlyReturnAllowed;
  (void)requiredIntermediateVariables;
  (void)nRequiredIntermediateVariables;
  (void)intermediateUpdate;
  if (eventModeUsed) {
    Instance probe;
    memset(&probe, 0, sizeof probe);
    probe.env = instanceEnvironment;
    probe.log = logMessage;
    fail(&probe, "fmi3InstantiateCoSimulation", "hasEventMode is false: eventModeUsed must be false");
    return NULL;
  }
  return instantiate(fmi3CoSimulation, instantiationToken, loggingOn, instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible,
                                               fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption) {
  (void)instanceName;
  (void)instantiationToken;
  (void)resourcePath;
  (void)visible;
  (void)loggingOn;
  (void)clockUpdate;
  (void)lockPreemption;
  (void)unlockPreemption;
  Instance probe;
  memset(&probe, 0, sizeof probe);
  probe.env = instanceEnvironment;
  probe.log = logMessage;
  fail(&probe, "fmi3InstantiateScheduledExecution", "the FMU has no scheduled-execution interface");
  return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) {
  if (!instance) return;
#ifdef LAG_ONCE
  --g_live_instances;
#endif
  free(instance);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
  (void)toleranceDefined;
  (void)tolerance;
  (void)stopTimeDefined;
  (void)stopTime;
  Instance* i = (Instance*)instance;
  if (i->m.phase != LAG_INSTANTIATED) return fail(i, "fmi3EnterInitializationMode", "not in the instantiated state");
  i->m.time = startTime;
  i->m.phase = LAG_INIT;
  return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
  Instance* i = (Instance*)instance;
  const char* why = "";
  if (i->m.phase != LAG_INIT) return fail(i, "fmi3ExitInitializationMode", "not in initialization mode");
  if (!lagExitInit(&i->m, &why)) return fail(i, "fmi3ExitInitializationMode", why);
  i->event_mode = i->type == fmi3ModelExchange;
  return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
  Instance* i = (Instance*)instance;
  if (i->type != fmi3ModelExchange) return fail(i, "fmi3EnterEventMode", "hasEventMode is false");
  i->event_mode = true;
  return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
  Instance* i = (Instance*)instance;
  logf_(i, fmi3OK, "logEvents", "terminated at t = %g after %d crossings", i->m.time, i->m.count);
  i->m.phase = LAG_TERMINATED;
  return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance) {
  Instance* i = (Instance*)instance;
  lagInit(&i->m);
  i->event_mode = false;
  return fmi3OK;
}

/* Float64, Int32 and Boolean have variables; Float64 arrays (LagArray) take lagElements values each,
 * the others one. */
fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, fmi3Float64 values[], size_t nValues) {
  Instance* i = (Instance*)instance;
  const char* why = "no Float64 variable has this value reference";
  size_t at = 0;
  for (size_t k = 0; k < nValueReferences; ++k) {
    const size_t n = lagElements(valueReferences[k]);
    if (n == 0) return fail(i, "fmi3GetFloat64", why);
    if (at + n > nValues) return fail(i, "fmi3GetFloat64", "nValues is smaller than the variables' elements");
    for (size_t e = 0; e < n; ++e)
      if (!lagGetElement(&i->m, valueReferences[k], e, &values[at++], &why)) return fail(i, "fmi3GetFloat64", why);
  }
  if (at != nValues) return fail(i, "fmi3GetFloat64", "nValues is not the variables' number of elements");
  return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, const fmi3Float64 values[], size_t nValues) {
  Instance* i = (Instance*)instance;
  const char* why = "no Float64 variable has this value reference";
  size_t at = 0;
  for (size_t k = 0; k < nValueReferences; ++k) {
    const size_t n = lagElements(valueReferences[k]);
    if (n == 0) return fail(i, "fmi3SetFloat64", why);
    if (at + n > nValues) return fail(i, "fmi3SetFloat64", "nValues is smaller than the variables' elements");
    for (size_t e = 0; e < n; ++e)
      if (!lagSetElement(&i->m, valueReferences[k], e, values[at++], &why)) return fail(i, "fmi3SetFloat64", why);
  }
  if (at != nValues) return fail(i, "fmi3SetFloat64", "nValues is not the variables' number of elements");
  return fmi3OK;
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, fmi3Int32 values[], size_t nValues) {
  Instance* i = (Instance*)instance;
  const char* why = "";
  if (nValues != nValueReferences) return fail(i, "fmi3GetInt32", "every variable is a scalar: nValues must equal nValueReferences");
  for (size_t k = 0; k < nValueReferences; ++k) {
    int v = 0;
    if (!lagGetInt(&i->m, valueReferences[k], &v, &why)) return fail(i, "fmi3GetInt32", why);
    values[k] = v;
  }
  return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, const fmi3Int32 values[], size_t nValues) {
  Instance* i = (Instance*)instance;
  const char* why = "";
  if (nValues != nValueReferences) return fail(i, "fmi3SetInt32", "every variable is a scalar: nValues must equal nValueReferences");
  for (size_t k = 0; k < nValueReferences; ++k)
    if (!lagSetInt(&i->m, valueReferences[k], values[k], &why)) return fail(i, "fmi3SetInt32", why);
  return fmi3OK;
}

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, fmi3Boolean values[], size_t nValues) {
  Instance* i = (Instance*)instance;
  const char* why = "";
  if (nValues != nValueReferences) return fail(i, "fmi3GetBoolean", "every variable is a scalar: nValues must equal nValueReferences");
  for (size_t k = 0; k < nValueReferences; ++k)
    if (!lagGetBool(&i->m, valueReferences[k], &values[k], &why)) return fail(i, "fmi3GetBoolean", why);
  return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, const fmi3Boolean values[], size_t nValues) {
  Instance* i = (Instance*)instance;
  const char* why = "";
  if (nValues != nValueReferences) return fail(i, "fmi3SetBoolean", "every variable is a scalar: nValues must equal nValueReferences");
  for (size_t k = 0; k < nValueReferences; ++k)
    if (!lagSetBool(&i->m, valueReferences[k], values[k], &why)) return fail(i, "fmi3SetBoolean", why);
  return fmi3OK;
}

/* The types the FMU has no variable of: only the empty call succeeds. */
#define LAG_NO_VARIABLES(Name, Type, Const)                                                          \
  fmi3Status fmi3Get##Name(fmi3Instance instance, const fmi3ValueReference valueReferences[],        \
                           size_t nValueReferences, Type values[], size_t nValues) {                 \
    (void)valueReferences;                                                                           \
    (void)values;                                                                                    \
    (void)nValues;                                                                                   \
    return nValueReferences == 0 ? fmi3OK                                                            \
                                 : fail((Instance*)instance, "fmi3Get" #Name, "the FMU has no " #Name " variables"); \
  }                                                                                                  \
  fmi3Status fmi3Set##Name(fmi3Instance instance, const fmi3ValueReference valueReferences[],        \
                           size_t nValueReferences, Const Type values[], size_t nValues) {           \
    (void)valueReferences;                                                                           \
    (void)values;                                                                                    \
    (void)nValues;                                                                                   \
    return nValueReferences == 0 ? fmi3OK                                                            \
                                 : fail((Instance*)instance, "fmi3Set" #Name, "the FMU has no " #Name " variables"); \
  }

LAG_NO_VARIABLES(Float32, fmi3Float32, const)
LAG_NO_VARIABLES(Int8, fmi3Int8, const)
LAG_NO_VARIABLES(UInt8, fmi3UInt8, const)
LAG_NO_VARIABLES(Int16, fmi3Int16, const)
LAG_NO_VARIABLES(UInt16, fmi3UInt16, const)
LAG_NO_VARIABLES(UInt32, fmi3UInt32, const)
LAG_NO_VARIABLES(Int64, fmi3Int64, const)
LAG_NO_VARIABLES(UInt64, fmi3UInt64, const)
LAG_NO_VARIABLES(String, fmi3String, const)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, size_t valueSizes[], fmi3Binary values[], size_t nValues) {
  (void)valueReferences;
  (void)valueSizes;
  (void)values;
  (void)nValues;
  return nValueReferences == 0 ? fmi3OK : fail((Instance*)instance, "fmi3GetBinary", "the FMU has no Binary variables");
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, const size_t valueSizes[], const fmi3Binary values[],
                         size_t nValues) {
  (void)valueReferences;
  (void)valueSizes;
  (void)values;
  (void)nValues;
  return nValueReferences == 0 ? fmi3OK : fail((Instance*)instance, "fmi3SetBinary", "the FMU has no Binary variables");
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, fmi3Clock values[]) {
  (void)valueReferences;
  (void)values;
  return nValueReferences == 0 ? fmi3OK : fail((Instance*)instance, "fmi3GetClock", "the FMU has no clocks");
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, const fmi3Clock values[]) {
  (void)valueReferences;
  (void)values;
  return nValueReferences == 0 ? fmi3OK : fail((Instance*)instance, "fmi3SetClock", "the FMU has no clocks");
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t* nDependencies) {
  (void)valueReference;
  (void)nDependencies;
  return fail((Instance*)instance, "fmi3GetNumberOfVariableDependencies", "not provided: read <ModelStructure>");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) {
  (void)dependent;
  (void)elementIndicesOfDependent;
  (void)independents;
  (void)elementIndicesOfIndependents;
  (void)dependencyKinds;
  (void)nDependencies;
  return fail((Instance*)instance, "fmi3GetVariableDependencies", "not provided: read <ModelStructure>");
}

/* An FMU state is a copy of the instance (model and mode). */
fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState* FMUState) {
  Instance* i = (Instance*)instance;
  Instance* copy = *FMUState ? (Instance*)*FMUState : (Instance*)malloc(sizeof(Instance));
  if (!copy) return fail(i, "fmi3GetFMUState", "out of memory");
  *copy = *i;
  *FMUState = copy;
  return fmi3OK;
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
  Instance* i = (Instance*)instance;
  if (!FMUState) return fail(i, "fmi3SetFMUState", "no state given");
  const Instance* saved = (const Instance*)FMUState;
  i->m = saved->m;
  i->event_mode = saved->event_mode;
  return fmi3OK;
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState* FMUState) {
  (void)instance;
  if (FMUState) {
    free(*FMUState);
    *FMUState = NULL;
  }
  return fmi3OK;
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t* size) {
  (void)FMUState;
  (void)size;
  return fail((Instance*)instance, "fmi3SerializedFMUStateSize", "canSerializeFMUState is false");
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size) {
  (void)FMUState;
  (void)serializedState;
  (void)size;
  return fail((Instance*)instance, "fmi3SerializeFMUState", "canSerializeFMUState is false");
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState* FMUState) {
  (void)serializedState;
  (void)size;
  (void)FMUState;
  return fail((Instance*)instance, "fmi3DeserializeFMUState", "canSerializeFMUState is false");
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                        size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                        size_t nSensitivity) {
  (void)unknowns;
  (void)nUnknowns;
  (void)knowns;
  (void)nKnowns;
  (void)seed;
  (void)nSeed;
  (void)sensitivity;
  (void)nSensitivity;
  return fail((Instance*)instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                    size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                                    const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                    size_t nSensitivity) {
  (void)unknowns;
  (void)nUnknowns;
  (void)knowns;
  (void)nKnowns;
  (void)seed;
  (void)nSeed;
  (void)sensitivity;
  (void)nSensitivity;
  return fail((Instance*)instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
  return fail((Instance*)instance, "fmi3EnterConfigurationMode", "the FMU has no structural parameters");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
  return fail((Instance*)instance, "fmi3ExitConfigurationMode", "the FMU has no structural parameters");
}

/* Clocks: the FMU has none (the macro leaves the value arrays unused). */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define LAG_NO_CLOCKS(Name, ...)                                                               \
  fmi3Status fmi3##Name(fmi3Instance instance, const fmi3ValueReference valueReferences[],     \
                        size_t nValueReferences, __VA_ARGS__) {                                \
    (void)valueReferences;                                                                     \
    return nValueReferences == 0 ? fmi3OK : fail((Instance*)instance, "fmi3" #Name, "the FMU has no clocks"); \
  }
LAG_NO_CLOCKS(GetIntervalDecimal, fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
LAG_NO_CLOCKS(GetIntervalFraction, fmi3UInt64 counters[], fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[])
LAG_NO_CLOCKS(GetShiftDecimal, fmi3Float64 shifts[])
LAG_NO_CLOCKS(GetShiftFraction, fmi3UInt64 counters[], fmi3UInt64 resolutions[])
LAG_NO_CLOCKS(SetIntervalDecimal, const fmi3Float64 intervals[])
LAG_NO_CLOCKS(SetIntervalFraction, const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
LAG_NO_CLOCKS(SetShiftDecimal, const fmi3Float64 shifts[])
LAG_NO_CLOCKS(SetShiftFraction, const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
#pragma GCC diagnostic pop

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
  (void)instance;
  return fmi3OK;
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean* discreteStatesNeedUpdate,
                                    fmi3Boolean* terminateSimulation, fmi3Boolean* nominalsOfContinuousStatesChanged,
                                    fmi3Boolean* valuesOfContinuousStatesChanged, fmi3Boolean* nextEventTimeDefined,
                                    fmi3Float64* nextEventTime) {
  Instance* i = (Instance*)instance;
  if (i->type != fmi3ModelExchange) return fail(i, "fmi3UpdateDiscreteStates", "hasEventMode is false");
  if (!i->event_mode) return fail(i, "fmi3UpdateDiscreteStates", "not in event mode");
  const int before = i->m.count;
  const bool was_reset = lagEventUpdate(&i->m);
  if (i->m.count != before) logf_(i, fmi3OK, "logEvents", "crossing %d at t = %g", i->m.count, i->m.time);
  double next = 0.0;
  const bool defined = lagNextTimeEvent(&i->m, &next);
  if (discreteStatesNeedUpdate) *discreteStatesNeedUpdate = false;
  if (terminateSimulation) *terminateSimulation = false;
  if (nominalsOfContinuousStatesChanged) *nominalsOfContinuousStatesChanged = false;
  if (valuesOfContinuousStatesChanged) *valuesOfContinuousStatesChanged = was_reset;
  if (nextEventTimeDefined) *nextEventTimeDefined = defined;
  if (nextEventTime) *nextEventTime = defined ? next : 0.0;
  return fmi3OK;
}

/* ---- model exchange ---- */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
  Instance* i = (Instance*)instance;
  if (i->type != fmi3ModelExchange) return fail(i, "fmi3EnterContinuousTimeMode", "a model-exchange function on a co-simulation instance");
  i->event_mode = false;
  return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean* enterEventMode, fmi3Boolean* terminateSimulation) {
  (void)instance;
  (void)noSetFMUStatePriorToCurrentPoint;
  *enterEventMode = false;
  *terminateSimulation = false;
  return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
  lagSetTime(&((Instance*)instance)->m, time);
  return fmi3OK;
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) {
  Instance* i = (Instance*)instance;
  if (nContinuousStates != 1) return fail(i, "fmi3SetContinuousStates", "the FMU has 1 continuous state");
  i->m.x = continuousStates[0];
  return fmi3OK;
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[],
                                             size_t nContinuousStates) {
  Instance* i = (Instance*)instance;
  if (nContinuousStates != 1) return fail(i, "fmi3GetContinuousStateDerivatives", "the FMU has 1 continuous state");
  derivatives[0] = lagDerivative(&i->m);
  return fmi3OK;
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t nEventIndicators) {
  Instance* i = (Instance*)instance;
  if (nEventIndicators != 1) return fail(i, "fmi3GetEventIndicators", "the FMU has 1 event indicator");
  eventIndicators[0] = lagIndicator(&i->m);
  return fmi3OK;
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[], size_t nContinuousStates) {
  Instance* i = (Instance*)instance;
  if (nContinuousStates != 1) return fail(i, "fmi3GetContinuousStates", "the FMU has 1 continuous state");
  continuousStates[0] = i->m.x;
  return fmi3OK;
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[], size_t nContinuousStates) {
  Instance* i = (Instance*)instance;
  if (nContinuousStates != 1) return fail(i, "fmi3GetNominalsOfContinuousStates", "the FMU has 1 continuous state");
  nominals[0] = 1.0;
  return fmi3OK;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t* nEventIndicators) {
  (void)instance;
  *nEventIndicators = 1;
  return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t* nContinuousStates) {
  (void)instance;
  *nContinuousStates = 1;
  return fmi3OK;
}

/* ---- co-simulation ---- */

fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
  return fail((Instance*)instance, "fmi3EnterStepMode", "hasEventMode is false: the FMU is in step mode after initialization");
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Int32 orders[], fmi3Float64 values[],
                                    size_t nValues) {
  (void)valueReferences;
  (void)nValueReferences;
  (void)orders;
  (void)values;
  (void)nValues;
  return fail((Instance*)instance, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0");
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
                      fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  (void)noSetFMUStatePriorToCurrentPoint;
  Instance* i = (Instance*)instance;
  const char* why = "";
  if (eventHandlingNeeded) *eventHandlingNeeded = false;
  if (terminateSimulation) *terminateSimulation = false;
  if (earlyReturn) *earlyReturn = false;
  if (lastSuccessfulTime) *lastSuccessfulTime = currentCommunicationPoint;
  if (i->type != fmi3CoSimulation) return fail(i, "fmi3DoStep", "a co-simulation function on a model-exchange instance");
  if (i->m.phase != LAG_RUNNING) return fail(i, "fmi3DoStep", "not initialized");
  if (!(communicationStepSize > 0.0)) return fail(i, "fmi3DoStep", "the communication step must be > 0");
  i->m.time = currentCommunicationPoint;
  const int before = i->m.count;
  if (!lagDoStep(&i->m, currentCommunicationPoint + communicationStepSize, &why)) return fail(i, "fmi3DoStep", why);
  if (i->m.count != before) logf_(i, fmi3OK, "logEvents", "%d crossings by t = %g", i->m.count, i->m.time);
  if (lastSuccessfulTime) *lastSuccessfulTime = i->m.time;
  return fmi3OK;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) {
  (void)clockReference;
  (void)activationTime;
  return fail((Instance*)instance, "fmi3ActivateModelPartition", "the FMU has no scheduled-execution interface");
}
