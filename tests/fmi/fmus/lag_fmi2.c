/* The test FMU's FMI 2.0 entry points (model exchange and co-simulation in one binary) over
 * lag_model.c. Compile definitions: LAG_TOKEN (the guid of its modelDescription.xml), LAG_ONCE. */
#define SUPERBLOCK_FMI2_DECLARE_FUNCTIONS
#include "superblock/fmi/fmi2.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lag_model.h"

typedef struct {
  LagModel m;
  fmi2Type type;
  fmi2CallbackFunctions cb;
  char name[128];
  bool logging;
} Instance;

#ifdef LAG_ONCE
static int g_live_instances = 0;
#endif

/* Messages are formatted here: the logger's own format string gets no '%'. */
static void logf_(const Instance* c, fmi2Status status, const char* category, const char* fmt, ...) {
  if (!c->cb.logger) return;
  if (status == fmi2OK && !c->logging) return;
  char text[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
  for (char* p = text; *p; ++p)
    if (*p == '%') *p = ' ';
  c->cb.logger(c->cb.componentEnvironment, c->name, status, category, text);
}

static fmi2Status fail(const Instance* c, const char* function, const char* why) {
  logf_(c, fmi2Error, "logStatusError", "%s: %s", function, why);
  return fmi2Error;
}

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  (void)nCategories;
  (void)categories;
  ((Instance*)c)->logging = loggingOn != fmi2False;
  return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
  (void)fmuResourceLocation;
  (void)visible;
  Instance probe;
  memset(&probe, 0, sizeof probe);
  if (functions) probe.cb = *functions;
  snprintf(probe.name, sizeof probe.name, "%s", instanceName ? instanceName : "?");
  if (!fmuGUID || strcmp(fmuGUID, LAG_TOKEN) != 0) {
    fail(&probe, "fmi2Instantiate", "the guid is not this FMU's (expected " LAG_TOKEN ")");
    return NULL;
  }
#ifdef LAG_ONCE
  if (g_live_instances > 0) {
    fail(&probe, "fmi2Instantiate", "this FMU can be instantiated only once per process");
    return NULL;
  }
#endif
  Instance* c = (Instance*)calloc(1, sizeof(Instance));
  if (!c) return NULL;
  *c = probe;
  c->type = fmuType;
  c->logging = loggingOn != fmi2False;
  lagInit(&c->m);
#ifdef LAG_ONCE
  ++g_live_instances;
#endif
  return c;
}

void fmi2FreeInstance(fmi2Component c) {
  if (!c) return;
#ifdef LAG_ONCE
  --g_live_instances;
#endif
  free(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  (void)toleranceDefined;
  (void)tolerance;
  (void)stopTimeDefined;
  (void)stopTime;
  Instance* i = (Instance*)c;
  if (i->m.phase != LAG_INSTANTIATED) return fail(i, "fmi2SetupExperiment", "called after initialization started");
  i->m.time = startTime;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  Instance* i = (Instance*)c;
  if (i->m.phase != LAG_INSTANTIATED) return fail(i, "fmi2EnterInitializationMode", "not in the instantiated state");
  i->m.phase = LAG_INIT;
  return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  Instance* i = (Instance*)c;
  const char* why = "";
  if (i->m.phase != LAG_INIT) return fail(i, "fmi2ExitInitializationMode", "not in initialization mode");
  if (!lagExitInit(&i->m, &why)) return fail(i, "fmi2ExitInitializationMode", why);
  return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
  Instance* i = (Instance*)c;
  logf_(i, fmi2OK, "logEvents", "terminated at t = %g after %d crossings", i->m.time, i->m.count);
  i->m.phase = LAG_TERMINATED;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
  lagInit(&((Instance*)c)->m);
  return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  Instance* i = (Instance*)c;
  const char* why = "";
  for (size_t k = 0; k < nvr; ++k)
    if (!lagGetReal(&i->m, vr[k], &value[k], &why)) return fail(i, "fmi2GetReal", why);
  return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
  Instance* i = (Instance*)c;
  const char* why = "";
  for (size_t k = 0; k < nvr; ++k)
    if (!lagGetInt(&i->m, vr[k], &value[k], &why)) return fail(i, "fmi2GetInteger", why);
  return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
  Instance* i = (Instance*)c;
  const char* why = "";
  for (size_t k = 0; k < nvr; ++k) {
    bool b = false;
    if (!lagGetBool(&i->m, vr[k], &b, &why)) return fail(i, "fmi2GetBoolean", why);
    value[k] = b ? fmi2True : fmi2False;
  }
  return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
  (void)vr;
  (void)value;
  return nvr == 0 ? fmi2OK : fail((Instance*)c, "fmi2GetString", "the FMU has no String variables");
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
  Instance* i = (Instance*)c;
  const char* why = "";
  for (size_t k = 0; k < nvr; ++k)
    if (!lagSetReal(&i->m, vr[k], value[k], &why)) return fail(i, "fmi2SetReal", why);
  return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
  Instance* i = (Instance*)c;
  const char* why = "";
  for (size_t k = 0; k < nvr; ++k)
    if (!lagSetInt(&i->m, vr[k], value[k], &why)) return fail(i, "fmi2SetInteger", why);
  return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
  Instance* i = (Instance*)c;
  const char* why = "";
  for (size_t k = 0; k < nvr; ++k)
    if (!lagSetBool(&i->m, vr[k], value[k] != fmi2False, &why)) return fail(i, "fmi2SetBoolean", why);
  return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
  (void)vr;
  (void)value;
  return nvr == 0 ? fmi2OK : fail((Instance*)c, "fmi2SetString", "the FMU has no String variables");
}

/* An FMU state is a copy of the model. */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  Instance* i = (Instance*)c;
  LagModel* copy = *FMUstate ? (LagModel*)*FMUstate : (LagModel*)malloc(sizeof(LagModel));
  if (!copy) return fail(i, "fmi2GetFMUstate", "out of memory");
  *copy = i->m;
  *FMUstate = copy;
  return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  Instance* i = (Instance*)c;
  if (!FMUstate) return fail(i, "fmi2SetFMUstate", "no state given");
  i->m = *(const LagModel*)FMUstate;
  return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  (void)c;
  if (FMUstate) {
    free(*FMUstate);
    *FMUstate = NULL;
  }
  return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
  (void)FMUstate;
  (void)size;
  return fail((Instance*)c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate is false");
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size) {
  (void)FMUstate;
  (void)serializedState;
  (void)size;
  return fail((Instance*)c, "fmi2SerializeFMUstate", "canSerializeFMUstate is false");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
  (void)serializedState;
  (void)size;
  (void)FMUstate;
  return fail((Instance*)c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate is false");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
  (void)vUnknown_ref;
  (void)nUnknown;
  (void)vKnown_ref;
  (void)nKnown;
  (void)dvKnown;
  (void)dvUnknown;
  return fail((Instance*)c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false");
}

/* ---- model exchange ---- */

static fmi2Status needMe(const Instance* i, const char* function) {
  return i->type == fmi2ModelExchange ? fmi2OK : fail(i, function, "a model-exchange function on a co-simulation instance");
}

fmi2Status fmi2EnterEventMode(fmi2Component c) { return needMe((Instance*)c, "fmi2EnterEventMode"); }

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
  Instance* i = (Instance*)c;
  if (needMe(i, "fmi2NewDiscreteStates") != fmi2OK) return fmi2Error;
  const int before = i->m.count;
  const bool was_reset = lagEventUpdate(&i->m);
  if (i->m.count != before) logf_(i, fmi2OK, "logEvents", "crossing %d at t = %g", i->m.count, i->m.time);
  double next = 0.0;
  info->newDiscreteStatesNeeded = fmi2False;
  info->terminateSimulation = fmi2False;
  info->nominalsOfContinuousStatesChanged = fmi2False;
  info->valuesOfContinuousStatesChanged = was_reset ? fmi2True : fmi2False;
  info->nextEventTimeDefined = lagNextTimeEvent(&i->m, &next) ? fmi2True : fmi2False;
  info->nextEventTime = next;
  return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { return needMe((Instance*)c, "fmi2EnterContinuousTimeMode"); }

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean* enterEventMode, fmi2Boolean* terminateSimulation) {
  (void)noSetFMUStatePriorToCurrentPoint;
  *enterEventMode = fmi2False;
  *terminateSimulation = fmi2False;
  return needMe((Instance*)c, "fmi2CompletedIntegratorStep");
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
  Instance* i = (Instance*)c;
  lagSetTime(&i->m, time);
  return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
  Instance* i = (Instance*)c;
  if (nx != 1) return fail(i, "fmi2SetContinuousStates", "the FMU has 1 continuous state");
  i->m.x = x[0];
  return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
  Instance* i = (Instance*)c;
  if (nx != 1) return fail(i, "fmi2GetDerivatives", "the FMU has 1 continuous state");
  derivatives[0] = lagDerivative(&i->m);
  return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni) {
  Instance* i = (Instance*)c;
  if (ni != 1) return fail(i, "fmi2GetEventIndicators", "the FMU has 1 event indicator");
  eventIndicators[0] = lagIndicator(&i->m);
  return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
  Instance* i = (Instance*)c;
  if (nx != 1) return fail(i, "fmi2GetContinuousStates", "the FMU has 1 continuous state");
  x[0] = i->m.x;
  return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
  Instance* i = (Instance*)c;
  if (nx != 1) return fail(i, "fmi2GetNominalsOfContinuousStates", "the FMU has 1 continuous state");
  x_nominal[0] = 1.0;
  return fmi2OK;
}

/* ---- co-simulation ---- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
  (void)vr;
  (void)nvr;
  (void)order;
  (void)value;
  return fail((Instance*)c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
  (void)vr;
  (void)nvr;
  (void)order;
  (void)value;
  return fail((Instance*)c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
  (void)noSetFMUStatePriorToCurrentPoint;
  Instance* i = (Instance*)c;
  const char* why = "";
  if (i->type != fmi2CoSimulation) return fail(i, "fmi2DoStep", "a co-simulation function on a model-exchange instance");
  if (i->m.phase != LAG_RUNNING) return fail(i, "fmi2DoStep", "not initialized");
  if (!(communicationStepSize > 0.0)) return fail(i, "fmi2DoStep", "the communication step must be > 0");
  i->m.time = currentCommunicationPoint;
  const int before = i->m.count;
  if (!lagDoStep(&i->m, currentCommunicationPoint + communicationStepSize, &why)) return fail(i, "fmi2DoStep", why);
  if (i->m.count != before)
    logf_(i, fmi2OK, "logEvents", "%d crossings by t = %g", i->m.count, i->m.time);
  return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return fail((Instance*)c, "fmi2CancelStep", "doStep never returns fmi2Pending");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  (void)s;
  (void)value;
  return fail((Instance*)c, "fmi2GetStatus", "doStep never returns fmi2Pending");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  Instance* i = (Instance*)c;
  if (s != fmi2LastSuccessfulTime) return fail(i, "fmi2GetRealStatus", "only fmi2LastSuccessfulTime");
  *value = i->m.time;
  return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
  (void)s;
  (void)value;
  return fail((Instance*)c, "fmi2GetIntegerStatus", "no integer status");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  Instance* i = (Instance*)c;
  if (s != fmi2Terminated) return fail(i, "fmi2GetBooleanStatus", "only fmi2Terminated");
  *value = fmi2False;
  return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
  (void)s;
  (void)value;
  return fail((Instance*)c, "fmi2GetStringStatus", "no string status");
}
