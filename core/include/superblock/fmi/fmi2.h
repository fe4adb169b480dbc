/* The FMI 2.0.4 C API (Functional Mock-up Interface, modelica.org), declared here from the
 * standard's text: platform types, enums, callback types, and for every function its function
 * type fmi2<Name>TYPE (a function type, as in the standard: a pointer to it is fmi2<Name>TYPE*).
 * An importer dlsyms "fmi2<Name>" and casts to fmi2<Name>TYPE*. An FMU built here defines
 * SUPERBLOCK_FMI2_DECLARE_FUNCTIONS before including this header to get the prototypes with
 * default visibility, then defines the functions.
 *
 * Call order (model exchange): fmi2Instantiate, fmi2SetupExperiment, set start values,
 * fmi2EnterInitializationMode, fmi2ExitInitializationMode, event iteration (fmi2NewDiscreteStates
 * until newDiscreteStatesNeeded is false), fmi2EnterContinuousTimeMode, then per step fmi2SetTime,
 * fmi2SetContinuousStates, fmi2GetDerivatives/fmi2GetEventIndicators,
 * fmi2CompletedIntegratorStep; fmi2EnterEventMode at events; fmi2Terminate, fmi2FreeInstance.
 * Co-simulation: fmi2Instantiate ... fmi2ExitInitializationMode, then fmi2DoStep per
 * communication step with inputs set before and outputs read after. */
#ifndef SUPERBLOCK_FMI_FMI2_H
#define SUPERBLOCK_FMI_FMI2_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Platform types ("default" platform) */
#define fmi2TypesPlatform "default"
#define fmi2Version "2.0"

typedef void* fmi2Component;            /* an instance of the FMU */
typedef void* fmi2ComponentEnvironment; /* the importer's pointer, passed back to callbacks */
typedef void* fmi2FMUstate;             /* a saved state of an instance */
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

/* Enums */
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;

typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;

typedef enum {
  fmi2DoStepStatus,
  fmi2PendingStatus,
  fmi2LastSuccessfulTime,
  fmi2Terminated
} fmi2StatusKind;

/* Callbacks */
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment componentEnvironment,
                                   fmi2String instanceName, fmi2Status status,
                                   fmi2String category, fmi2String message, ...);
typedef void* (*fmi2CallbackAllocateMemory)(size_t nobj, size_t size);
typedef void (*fmi2CallbackFreeMemory)(void* obj);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment componentEnvironment, fmi2Status status);

typedef struct {
  fmi2CallbackLogger logger;
  fmi2CallbackAllocateMemory allocateMemory;
  fmi2CallbackFreeMemory freeMemory;
  fmi2StepFinished stepFinished;
  fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
  fmi2Boolean newDiscreteStatesNeeded;
  fmi2Boolean terminateSimulation;
  fmi2Boolean nominalsOfContinuousStatesChanged;
  fmi2Boolean valuesOfContinuousStatesChanged;
  fmi2Boolean nextEventTimeDefined;
  fmi2Real nextEventTime;
} fmi2EventInfo;

/* Common functions */
typedef const char* fmi2GetTypesPlatformTYPE(void);
typedef const char* fmi2GetVersionTYPE(void);
typedef fmi2Status fmi2SetDebugLoggingTYPE(fmi2Component c, fmi2Boolean loggingOn,
                                           size_t nCategories, const fmi2String categories[]);
typedef fmi2Component fmi2InstantiateTYPE(fmi2String instanceName, fmi2Type fmuType,
                                          fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                          const fmi2CallbackFunctions* functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn);
typedef void fmi2FreeInstanceTYPE(fmi2Component c);
typedef fmi2Status fmi2SetupExperimentTYPE(fmi2Component c, fmi2Boolean toleranceDefined,
                                           fmi2Real tolerance, fmi2Real startTime,
                                           fmi2Boolean stopTimeDefined, fmi2Real stopTime);
typedef fmi2Status fmi2EnterInitializationModeTYPE(fmi2Component c);
typedef fmi2Status fmi2ExitInitializationModeTYPE(fmi2Component c);
typedef fmi2Status fmi2TerminateTYPE(fmi2Component c);
typedef fmi2Status fmi2ResetTYPE(fmi2Component c);

typedef fmi2Status fmi2GetRealTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   fmi2Real value[]);
typedef fmi2Status fmi2GetIntegerTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[]);
typedef fmi2Status fmi2GetBooleanTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Boolean value[]);
typedef fmi2Status fmi2GetStringTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     fmi2String value[]);
typedef fmi2Status fmi2SetRealTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[]);
typedef fmi2Status fmi2SetIntegerTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Integer value[]);
typedef fmi2Status fmi2SetBooleanTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Boolean value[]);
typedef fmi2Status fmi2SetStringTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     const fmi2String value[]);

typedef fmi2Status fmi2GetFMUstateTYPE(fmi2Component c, fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2SetFMUstateTYPE(fmi2Component c, fmi2FMUstate FMUstate);
typedef fmi2Status fmi2FreeFMUstateTYPE(fmi2Component c, fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2SerializedFMUstateSizeTYPE(fmi2Component c, fmi2FMUstate FMUstate,
                                                  size_t* size);
typedef fmi2Status fmi2SerializeFMUstateTYPE(fmi2Component c, fmi2FMUstate FMUstate,
                                             fmi2Byte serializedState[], size_t size);
typedef fmi2Status fmi2DeSerializeFMUstateTYPE(fmi2Component c, const fmi2Byte serializedState[],
                                               size_t size, fmi2FMUstate* FMUstate);
typedef fmi2Status fmi2GetDirectionalDerivativeTYPE(fmi2Component c,
                                                    const fmi2ValueReference vUnknown_ref[],
                                                    size_t nUnknown,
                                                    const fmi2ValueReference vKnown_ref[],
                                                    size_t nKnown, const fmi2Real dvKnown[],
                                                    fmi2Real dvUnknown[]);

/* Model exchange */
typedef fmi2Status fmi2EnterEventModeTYPE(fmi2Component c);
typedef fmi2Status fmi2NewDiscreteStatesTYPE(fmi2Component c, fmi2EventInfo* fmi2eventInfo);
typedef fmi2Status fmi2EnterContinuousTimeModeTYPE(fmi2Component c);
typedef fmi2Status fmi2CompletedIntegratorStepTYPE(fmi2Component c,
                                                   fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                                   fmi2Boolean* enterEventMode,
                                                   fmi2Boolean* terminateSimulation);
typedef fmi2Status fmi2SetTimeTYPE(fmi2Component c, fmi2Real time);
typedef fmi2Status fmi2SetContinuousStatesTYPE(fmi2Component c, const fmi2Real x[], size_t nx);
typedef fmi2Status fmi2GetDerivativesTYPE(fmi2Component c, fmi2Real derivatives[], size_t nx);
typedef fmi2Status fmi2GetEventIndicatorsTYPE(fmi2Component c, fmi2Real eventIndicators[],
                                              size_t ni);
typedef fmi2Status fmi2GetContinuousStatesTYPE(fmi2Component c, fmi2Real x[], size_t nx);
typedef fmi2Status fmi2GetNominalsOfContinuousStatesTYPE(fmi2Component c, fmi2Real x_nominal[],
                                                         size_t nx);

/* Co-simulation */
typedef fmi2Status fmi2SetRealInputDerivativesTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                                   size_t nvr, const fmi2Integer order[],
                                                   const fmi2Real value[]);
typedef fmi2Status fmi2GetRealOutputDerivativesTYPE(fmi2Component c,
                                                    const fmi2ValueReference vr[], size_t nvr,
                                                    const fmi2Integer order[], fmi2Real value[]);
typedef fmi2Status fmi2DoStepTYPE(fmi2Component c, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize,
                                  fmi2Boolean noSetFMUStatePriorToCurrentPoint);
typedef fmi2Status fmi2CancelStepTYPE(fmi2Component c);
typedef fmi2Status fmi2GetStatusTYPE(fmi2Component c, const fmi2StatusKind s, fmi2Status* value);
typedef fmi2Status fmi2GetRealStatusTYPE(fmi2Component c, const fmi2StatusKind s, fmi2Real* value);
typedef fmi2Status fmi2GetIntegerStatusTYPE(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Integer* value);
typedef fmi2Status fmi2GetBooleanStatusTYPE(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Boolean* value);
typedef fmi2Status fmi2GetStringStatusTYPE(fmi2Component c, const fmi2StatusKind s,
                                           fmi2String* value);

#ifdef SUPERBLOCK_FMI2_DECLARE_FUNCTIONS
#if defined(__GNUC__) || defined(__clang__)
#define SUPERBLOCK_FMI2_EXPORT __attribute__((visibility("default")))
#else
#define SUPERBLOCK_FMI2_EXPORT
#endif
SUPERBLOCK_FMI2_EXPORT fmi2GetTypesPlatformTYPE fmi2GetTypesPlatform;
SUPERBLOCK_FMI2_EXPORT fmi2GetVersionTYPE fmi2GetVersion;
SUPERBLOCK_FMI2_EXPORT fmi2SetDebugLoggingTYPE fmi2SetDebugLogging;
SUPERBLOCK_FMI2_EXPORT fmi2InstantiateTYPE fmi2Instantiate;
SUPERBLOCK_FMI2_EXPORT fmi2FreeInstanceTYPE fmi2FreeInstance;
SUPERBLOCK_FMI2_EXPORT fmi2SetupExperimentTYPE fmi2SetupExperiment;
SUPERBLOCK_FMI2_EXPORT fmi2EnterInitializationModeTYPE fmi2EnterInitializationMode;
SUPERBLOCK_FMI2_EXPORT fmi2ExitInitializationModeTYPE fmi2ExitInitializationMode;
SUPERBLOCK_FMI2_EXPORT fmi2TerminateTYPE fmi2Terminate;
SUPERBLOCK_FMI2_EXPORT fmi2ResetTYPE fmi2Reset;
SUPERBLOCK_FMI2_EXPORT fmi2GetRealTYPE fmi2GetReal;
SUPERBLOCK_FMI2_EXPORT fmi2GetIntegerTYPE fmi2GetInteger;
SUPERBLOCK_FMI2_EXPORT fmi2GetBooleanTYPE fmi2GetBoolean;
SUPERBLOCK_FMI2_EXPORT fmi2GetStringTYPE fmi2GetString;
SUPERBLOCK_FMI2_EXPORT fmi2SetRealTYPE fmi2SetReal;
SUPERBLOCK_FMI2_EXPORT fmi2SetIntegerTYPE fmi2SetInteger;
SUPERBLOCK_FMI2_EXPORT fmi2SetBooleanTYPE fmi2SetBoolean;
SUPERBLOCK_FMI2_EXPORT fmi2SetStringTYPE fmi2SetString;
SUPERBLOCK_FMI2_EXPORT fmi2GetFMUstateTYPE fmi2GetFMUstate;
SUPERBLOCK_FMI2_EXPORT fmi2SetFMUstateTYPE fmi2SetFMUstate;
SUPERBLOCK_FMI2_EXPORT fmi2FreeFMUstateTYPE fmi2FreeFMUstate;
SUPERBLOCK_FMI2_EXPORT fmi2SerializedFMUstateSizeTYPE fmi2SerializedFMUstateSize;
SUPERBLOCK_FMI2_EXPORT fmi2SerializeFMUstateTYPE fmi2SerializeFMUstate;
SUPERBLOCK_FMI2_EXPORT fmi2DeSerializeFMUstateTYPE fmi2DeSerializeFMUstate;
SUPERBLOCK_FMI2_EXPORT fmi2GetDirectionalDerivativeTYPE fmi2GetDirectionalDerivative;
SUPERBLOCK_FMI2_EXPORT fmi2EnterEventModeTYPE fmi2EnterEventMode;
SUPERBLOCK_FMI2_EXPORT fmi2NewDiscreteStatesTYPE fmi2NewDiscreteStates;
SUPERBLOCK_FMI2_EXPORT fmi2EnterContinuousTimeModeTYPE fmi2EnterContinuousTimeMode;
SUPERBLOCK_FMI2_EXPORT fmi2CompletedIntegratorStepTYPE fmi2CompletedIntegratorStep;
SUPERBLOCK_FMI2_EXPORT fmi2SetTimeTYPE fmi2SetTime;
SUPERBLOCK_FMI2_EXPORT fmi2SetContinuousStatesTYPE fmi2SetContinuousStates;
SUPERBLOCK_FMI2_EXPORT fmi2GetDerivativesTYPE fmi2GetDerivatives;
SUPERBLOCK_FMI2_EXPORT fmi2GetEventIndicatorsTYPE fmi2GetEventIndicators;
SUPERBLOCK_FMI2_EXPORT fmi2GetContinuousStatesTYPE fmi2GetContinuousStates;
SUPERBLOCK_FMI2_EXPORT fmi2GetNominalsOfContinuousStatesTYPE fmi2GetNominalsOfContinuousStates;
SUPERBLOCK_FMI2_EXPORT fmi2SetRealInputDerivativesTYPE fmi2SetRealInputDerivatives;
SUPERBLOCK_FMI2_EXPORT fmi2GetRealOutputDerivativesTYPE fmi2GetRealOutputDerivatives;
SUPERBLOCK_FMI2_EXPORT fmi2DoStepTYPE fmi2DoStep;
SUPERBLOCK_FMI2_EXPORT fmi2CancelStepTYPE fmi2CancelStep;
SUPERBLOCK_FMI2_EXPORT fmi2GetStatusTYPE fmi2GetStatus;
SUPERBLOCK_FMI2_EXPORT fmi2GetRealStatusTYPE fmi2GetRealStatus;
SUPERBLOCK_FMI2_EXPORT fmi2GetIntegerStatusTYPE fmi2GetIntegerStatus;
SUPERBLOCK_FMI2_EXPORT fmi2GetBooleanStatusTYPE fmi2GetBooleanStatus;
SUPERBLOCK_FMI2_EXPORT fmi2GetStringStatusTYPE fmi2GetStringStatus;
#endif

#ifdef __cplusplus
}
#endif

#endif
