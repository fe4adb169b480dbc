/* The FMI 3.0 C API (Functional Mock-up Interface, modelica.org), declared here from the
 * standard's text: platform types, enums, callback types, and for every function its function
 * type fmi3<Name>TYPE (a function type, as in the standard: a pointer to it is fmi3<Name>TYPE*).
 * An importer dlsyms "fmi3<Name>" and casts to fmi3<Name>TYPE*. An FMU built here defines
 * SUPERBLOCK_FMI3_DECLARE_FUNCTIONS before including this header to get the prototypes with
 * default visibility, then defines the functions.
 *
 * Call order (model exchange): fmi3InstantiateModelExchange, set start values,
 * fmi3EnterInitializationMode, fmi3ExitInitializationMode (now in event mode), event iteration
 * (fmi3UpdateDiscreteStates until discreteStatesNeedUpdate is false), fmi3EnterContinuousTimeMode,
 * then per step fmi3SetTime, fmi3SetContinuousStates, fmi3GetContinuousStateDerivatives /
 * fmi3GetEventIndicators, fmi3CompletedIntegratorStep; fmi3EnterEventMode at events;
 * fmi3Terminate, fmi3FreeInstance. Co-simulation: fmi3InstantiateCoSimulation ...
 * fmi3ExitInitializationMode (step mode unless eventModeUsed), then fmi3DoStep per communication
 * step with inputs set before and outputs read after. */
#ifndef SUPERBLOCK_FMI_FMI3_H
#define SUPERBLOCK_FMI_FMI3_H

#include <stddef.h>
#include <stdint.h>
#ifndef __cplusplus
#include <stdbool.h>
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define fmi3Version "3.0"

/* Platform types */
typedef void* fmi3Instance;            /* an instance of the FMU */
typedef void* fmi3InstanceEnvironment; /* the importer's pointer, passed back to callbacks */
typedef void* fmi3FMUState;            /* a saved state of an instance */
typedef uint32_t fmi3ValueReference;
typedef float fmi3Float32;
typedef double fmi3Float64;
typedef int8_t fmi3Int8;
typedef uint8_t fmi3UInt8;
typedef int16_t fmi3Int16;
typedef uint16_t fmi3UInt16;
typedef int32_t fmi3Int32;
typedef uint32_t fmi3UInt32;
typedef int64_t fmi3Int64;
typedef uint64_t fmi3UInt64;
typedef bool fmi3Boolean;
typedef char fmi3Char;
typedef const fmi3Char* fmi3String;
typedef uint8_t fmi3Byte;
typedef const fmi3Byte* fmi3Binary;
typedef bool fmi3Clock;

#define fmi3True true
#define fmi3False false
#define fmi3ClockActive true
#define fmi3ClockInactive false

/* Enums */
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;

typedef enum {
  fmi3ModelExchange,
  fmi3CoSimulation,
  fmi3ScheduledExecution
} fmi3InterfaceType;

typedef enum {
  fmi3Independent,
  fmi3Constant,
  fmi3Fixed,
  fmi3Tunable,
  fmi3Discrete,
  fmi3Dependent
} fmi3DependencyKind;

typedef enum {
  fmi3IntervalNotYetKnown,
  fmi3IntervalUnchanged,
  fmi3IntervalChanged
} fmi3IntervalQualifier;

/* Callbacks */
typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment instanceEnvironment,
                                       fmi3Status status, fmi3String category,
                                       fmi3String message);
typedef void (*fmi3ClockUpdateCallback)(fmi3InstanceEnvironment instanceEnvironment);
typedef void (*fmi3IntermediateUpdateCallback)(fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3Float64 intermediateUpdateTime,
                                               fmi3Boolean intermediateVariableSetRequested,
                                               fmi3Boolean intermediateVariableGetAllowed,
                                               fmi3Boolean intermediateStepFinished,
                                               fmi3Boolean canReturnEarly,
                                               fmi3Boolean* earlyReturnRequested,
                                               fmi3Float64* earlyReturnTime);
typedef void (*fmi3LockPreemptionCallback)(void);
typedef void (*fmi3UnlockPreemptionCallback)(void);

/* Inquire version, set debug logging */
typedef const char* fmi3GetVersionTYPE(void);
typedef fmi3Status fmi3SetDebugLoggingTYPE(fmi3Instance instance, fmi3Boolean loggingOn,
                                           size_t nCategories, const fmi3String categories[]);

/* Creation and destruction */
typedef fmi3Instance fmi3InstantiateModelExchangeTYPE(fmi3String instanceName,
                                                      fmi3String instantiationToken,
                                                      fmi3String resourcePath,
                                                      fmi3Boolean visible, fmi3Boolean loggingOn,
                                                      fmi3InstanceEnvironment instanceEnvironment,
                                                      fmi3LogMessageCallback logMessage);
typedef fmi3Instance fmi3InstantiateCoSimulationTYPE(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate);
typedef fmi3Instance fmi3InstantiateScheduledExecutionTYPE(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
    fmi3LockPreemptionCallback lockPreemption, fmi3UnlockPreemptionCallback unlockPreemption);
typedef void fmi3FreeInstanceTYPE(fmi3Instance instance);

/* Initialization, termination, reset */
typedef fmi3Status fmi3EnterInitializationModeTYPE(fmi3Instance instance,
                                                   fmi3Boolean toleranceDefined,
                                                   fmi3Float64 tolerance, fmi3Float64 startTime,
                                                   fmi3Boolean stopTimeDefined,
                                                   fmi3Float64 stopTime);
typedef fmi3Status fmi3ExitInitializationModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3EnterEventModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3TerminateTYPE(fmi3Instance instance);
typedef fmi3Status fmi3ResetTYPE(fmi3Instance instance);

/* Getting and setting variable values */
typedef fmi3Status fmi3GetFloat32TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3Float32 values[], size_t nValues);
typedef fmi3Status fmi3SetFloat32TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3Float32 values[], size_t nValues);
typedef fmi3Status fmi3GetFloat64TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3Float64 values[], size_t nValues);
typedef fmi3Status fmi3SetFloat64TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3Float64 values[], size_t nValues);
typedef fmi3Status fmi3GetInt8TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3Int8 values[], size_t nValues);
typedef fmi3Status fmi3SetInt8TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3Int8 values[], size_t nValues);
typedef fmi3Status fmi3GetUInt8TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3UInt8 values[], size_t nValues);
typedef fmi3Status fmi3SetUInt8TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3UInt8 values[], size_t nValues);
typedef fmi3Status fmi3GetInt16TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3Int16 values[], size_t nValues);
typedef fmi3Status fmi3SetInt16TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3Int16 values[], size_t nValues);
typedef fmi3Status fmi3GetUInt16TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3UInt16 values[], size_t nValues);
typedef fmi3Status fmi3SetUInt16TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3UInt16 values[], size_t nValues);
typedef fmi3Status fmi3GetInt32TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3Int32 values[], size_t nValues);
typedef fmi3Status fmi3SetInt32TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3Int32 values[], size_t nValues);
typedef fmi3Status fmi3GetUInt32TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3UInt32 values[], size_t nValues);
typedef fmi3Status fmi3SetUInt32TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3UInt32 values[], size_t nValues);
typedef fmi3Status fmi3GetInt64TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3Int64 values[], size_t nValues);
typedef fmi3Status fmi3SetInt64TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3Int64 values[], size_t nValues);
typedef fmi3Status fmi3GetUInt64TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3UInt64 values[], size_t nValues);
typedef fmi3Status fmi3SetUInt64TYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3UInt64 values[], size_t nValues);
typedef fmi3Status fmi3GetBooleanTYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3Boolean values[], size_t nValues);
typedef fmi3Status fmi3SetBooleanTYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3Boolean values[], size_t nValues);
typedef fmi3Status fmi3GetStringTYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, fmi3String values[], size_t nValues);
typedef fmi3Status fmi3SetStringTYPE(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                 size_t nValueReferences, const fmi3String values[], size_t nValues);
typedef fmi3Status fmi3GetBinaryTYPE(fmi3Instance instance,
                                     const fmi3ValueReference valueReferences[],
                                     size_t nValueReferences, size_t valueSizes[],
                                     fmi3Binary values[], size_t nValues);
typedef fmi3Status fmi3SetBinaryTYPE(fmi3Instance instance,
                                     const fmi3ValueReference valueReferences[],
                                     size_t nValueReferences, const size_t valueSizes[],
                                     const fmi3Binary values[], size_t nValues);
typedef fmi3Status fmi3GetClockTYPE(fmi3Instance instance,
                                    const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, fmi3Clock values[]);
typedef fmi3Status fmi3SetClockTYPE(fmi3Instance instance,
                                    const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Clock values[]);

/* Variable dependency information */
typedef fmi3Status fmi3GetNumberOfVariableDependenciesTYPE(fmi3Instance instance,
                                                           fmi3ValueReference valueReference,
                                                           size_t* nDependencies);
typedef fmi3Status fmi3GetVariableDependenciesTYPE(fmi3Instance instance,
                                                   fmi3ValueReference dependent,
                                                   size_t elementIndicesOfDependent[],
                                                   fmi3ValueReference independents[],
                                                   size_t elementIndicesOfIndependents[],
                                                   fmi3DependencyKind dependencyKinds[],
                                                   size_t nDependencies);

/* FMU state */
typedef fmi3Status fmi3GetFMUStateTYPE(fmi3Instance instance, fmi3FMUState* FMUState);
typedef fmi3Status fmi3SetFMUStateTYPE(fmi3Instance instance, fmi3FMUState FMUState);
typedef fmi3Status fmi3FreeFMUStateTYPE(fmi3Instance instance, fmi3FMUState* FMUState);
typedef fmi3Status fmi3SerializedFMUStateSizeTYPE(fmi3Instance instance, fmi3FMUState FMUState,
                                                  size_t* size);
typedef fmi3Status fmi3SerializeFMUStateTYPE(fmi3Instance instance, fmi3FMUState FMUState,
                                             fmi3Byte serializedState[], size_t size);
typedef fmi3Status fmi3DeserializeFMUStateTYPE(fmi3Instance instance,
                                               const fmi3Byte serializedState[], size_t size,
                                               fmi3FMUState* FMUState);

/* Partial derivatives */
typedef fmi3Status fmi3GetDirectionalDerivativeTYPE(fmi3Instance instance,
                                                    const fmi3ValueReference unknowns[],
                                                    size_t nUnknowns,
                                                    const fmi3ValueReference knowns[],
                                                    size_t nKnowns, const fmi3Float64 seed[],
                                                    size_t nSeed, fmi3Float64 sensitivity[],
                                                    size_t nSensitivity);
typedef fmi3Status fmi3GetAdjointDerivativeTYPE(fmi3Instance instance,
                                                const fmi3ValueReference unknowns[],
                                                size_t nUnknowns,
                                                const fmi3ValueReference knowns[], size_t nKnowns,
                                                const fmi3Float64 seed[], size_t nSeed,
                                                fmi3Float64 sensitivity[], size_t nSensitivity);

/* Configuration mode */
typedef fmi3Status fmi3EnterConfigurationModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3ExitConfigurationModeTYPE(fmi3Instance instance);

/* Clocks */
typedef fmi3Status fmi3GetIntervalDecimalTYPE(fmi3Instance instance,
                                              const fmi3ValueReference valueReferences[],
                                              size_t nValueReferences, fmi3Float64 intervals[],
                                              fmi3IntervalQualifier qualifiers[]);
typedef fmi3Status fmi3GetIntervalFractionTYPE(fmi3Instance instance,
                                               const fmi3ValueReference valueReferences[],
                                               size_t nValueReferences, fmi3UInt64 counters[],
                                               fmi3UInt64 resolutions[],
                                               fmi3IntervalQualifier qualifiers[]);
typedef fmi3Status fmi3GetShiftDecimalTYPE(fmi3Instance instance,
                                           const fmi3ValueReference valueReferences[],
                                           size_t nValueReferences, fmi3Float64 shifts[]);
typedef fmi3Status fmi3GetShiftFractionTYPE(fmi3Instance instance,
                                            const fmi3ValueReference valueReferences[],
                                            size_t nValueReferences, fmi3UInt64 counters[],
                                            fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3SetIntervalDecimalTYPE(fmi3Instance instance,
                                              const fmi3ValueReference valueReferences[],
                                              size_t nValueReferences,
                                              const fmi3Float64 intervals[]);
typedef fmi3Status fmi3SetIntervalFractionTYPE(fmi3Instance instance,
                                               const fmi3ValueReference valueReferences[],
                                               size_t nValueReferences,
                                               const fmi3UInt64 counters[],
                                               const fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3SetShiftDecimalTYPE(fmi3Instance instance,
                                           const fmi3ValueReference valueReferences[],
                                           size_t nValueReferences, const fmi3Float64 shifts[]);
typedef fmi3Status fmi3SetShiftFractionTYPE(fmi3Instance instance,
                                            const fmi3ValueReference valueReferences[],
                                            size_t nValueReferences, const fmi3UInt64 counters[],
                                            const fmi3UInt64 resolutions[]);
typedef fmi3Status fmi3EvaluateDiscreteStatesTYPE(fmi3Instance instance);
typedef fmi3Status fmi3UpdateDiscreteStatesTYPE(fmi3Instance instance,
                                                fmi3Boolean* discreteStatesNeedUpdate,
                                                fmi3Boolean* terminateSimulation,
                                                fmi3Boolean* nominalsOfContinuousStatesChanged,
                                                fmi3Boolean* valuesOfContinuousStatesChanged,
                                                fmi3Boolean* nextEventTimeDefined,
                                                fmi3Float64* nextEventTime);

/* Model exchange */
typedef fmi3Status fmi3EnterContinuousTimeModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3CompletedIntegratorStepTYPE(fmi3Instance instance,
                                                   fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                                   fmi3Boolean* enterEventMode,
                                                   fmi3Boolean* terminateSimulation);
typedef fmi3Status fmi3SetTimeTYPE(fmi3Instance instance, fmi3Float64 time);
typedef fmi3Status fmi3SetContinuousStatesTYPE(fmi3Instance instance,
                                               const fmi3Float64 continuousStates[],
                                               size_t nContinuousStates);
typedef fmi3Status fmi3GetContinuousStateDerivativesTYPE(fmi3Instance instance,
                                                         fmi3Float64 derivatives[],
                                                         size_t nContinuousStates);
typedef fmi3Status fmi3GetEventIndicatorsTYPE(fmi3Instance instance,
                                              fmi3Float64 eventIndicators[],
                                              size_t nEventIndicators);
typedef fmi3Status fmi3GetContinuousStatesTYPE(fmi3Instance instance,
                                               fmi3Float64 continuousStates[],
                                               size_t nContinuousStates);
typedef fmi3Status fmi3GetNominalsOfContinuousStatesTYPE(fmi3Instance instance,
                                                         fmi3Float64 nominals[],
                                                         size_t nContinuousStates);
typedef fmi3Status fmi3GetNumberOfEventIndicatorsTYPE(fmi3Instance instance,
                                                      size_t* nEventIndicators);
typedef fmi3Status fmi3GetNumberOfContinuousStatesTYPE(fmi3Instance instance,
                                                       size_t* nContinuousStates);

/* Co-simulation */
typedef fmi3Status fmi3EnterStepModeTYPE(fmi3Instance instance);
typedef fmi3Status fmi3GetOutputDerivativesTYPE(fmi3Instance instance,
                                                const fmi3ValueReference valueReferences[],
                                                size_t nValueReferences,
                                                const fmi3Int32 orders[], fmi3Float64 values[],
                                                size_t nValues);
typedef fmi3Status fmi3DoStepTYPE(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                                  fmi3Float64 communicationStepSize,
                                  fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                  fmi3Boolean* eventHandlingNeeded,
                                  fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn,
                                  fmi3Float64* lastSuccessfulTime);

/* Scheduled execution */
typedef fmi3Status fmi3ActivateModelPartitionTYPE(fmi3Instance instance,
                                                  fmi3ValueReference clockReference,
                                                  fmi3Float64 activationTime);

#ifdef SUPERBLOCK_FMI3_DECLARE_FUNCTIONS
#if defined(__GNUC__) || defined(__clang__)
#define SUPERBLOCK_FMI3_EXPORT __attribute__((visibility("default")))
#else
#define SUPERBLOCK_FMI3_EXPORT
#endif
#define SUPERBLOCK_FMI3_FN(name) SUPERBLOCK_FMI3_EXPORT name##TYPE name;
SUPERBLOCK_FMI3_FN(fmi3GetVersion)
SUPERBLOCK_FMI3_FN(fmi3SetDebugLogging)
SUPERBLOCK_FMI3_FN(fmi3InstantiateModelExchange)
SUPERBLOCK_FMI3_FN(fmi3InstantiateCoSimulation)
SUPERBLOCK_FMI3_FN(fmi3InstantiateScheduledExecution)
SUPERBLOCK_FMI3_FN(fmi3FreeInstance)
SUPERBLOCK_FMI3_FN(fmi3EnterInitializationMode)
SUPERBLOCK_FMI3_FN(fmi3ExitInitializationMode)
SUPERBLOCK_FMI3_FN(fmi3EnterEventMode)
SUPERBLOCK_FMI3_FN(fmi3Terminate)
SUPERBLOCK_FMI3_FN(fmi3Reset)
SUPERBLOCK_FMI3_FN(fmi3GetFloat32)
SUPERBLOCK_FMI3_FN(fmi3GetFloat64)
SUPERBLOCK_FMI3_FN(fmi3GetInt8)
SUPERBLOCK_FMI3_FN(fmi3GetUInt8)
SUPERBLOCK_FMI3_FN(fmi3GetInt16)
SUPERBLOCK_FMI3_FN(fmi3GetUInt16)
SUPERBLOCK_FMI3_FN(fmi3GetInt32)
SUPERBLOCK_FMI3_FN(fmi3GetUInt32)
SUPERBLOCK_FMI3_FN(fmi3GetInt64)
SUPERBLOCK_FMI3_FN(fmi3GetUInt64)
SUPERBLOCK_FMI3_FN(fmi3GetBoolean)
SUPERBLOCK_FMI3_FN(fmi3GetString)
SUPERBLOCK_FMI3_FN(fmi3GetBinary)
SUPERBLOCK_FMI3_FN(fmi3GetClock)
SUPERBLOCK_FMI3_FN(fmi3SetFloat32)
SUPERBLOCK_FMI3_FN(fmi3SetFloat64)
SUPERBLOCK_FMI3_FN(fmi3SetInt8)
SUPERBLOCK_FMI3_FN(fmi3SetUInt8)
SUPERBLOCK_FMI3_FN(fmi3SetInt16)
SUPERBLOCK_FMI3_FN(fmi3SetUInt16)
SUPERBLOCK_FMI3_FN(fmi3SetInt32)
SUPERBLOCK_FMI3_FN(fmi3SetUInt32)
SUPERBLOCK_FMI3_FN(fmi3SetInt64)
SUPERBLOCK_FMI3_FN(fmi3SetUInt64)
SUPERBLOCK_FMI3_FN(fmi3SetBoolean)
SUPERBLOCK_FMI3_FN(fmi3SetString)
SUPERBLOCK_FMI3_FN(fmi3SetBinary)
SUPERBLOCK_FMI3_FN(fmi3SetClock)
SUPERBLOCK_FMI3_FN(fmi3GetNumberOfVariableDependencies)
SUPERBLOCK_FMI3_FN(fmi3GetVariableDependencies)
SUPERBLOCK_FMI3_FN(fmi3GetFMUState)
SUPERBLOCK_FMI3_FN(fmi3SetFMUState)
SUPERBLOCK_FMI3_FN(fmi3FreeFMUState)
SUPERBLOCK_FMI3_FN(fmi3SerializedFMUStateSize)
SUPERBLOCK_FMI3_FN(fmi3SerializeFMUState)
SUPERBLOCK_FMI3_FN(fmi3DeserializeFMUState)
SUPERBLOCK_FMI3_FN(fmi3GetDirectionalDerivative)
SUPERBLOCK_FMI3_FN(fmi3GetAdjointDerivative)
SUPERBLOCK_FMI3_FN(fmi3EnterConfigurationMode)
SUPERBLOCK_FMI3_FN(fmi3ExitConfigurationMode)
SUPERBLOCK_FMI3_FN(fmi3GetIntervalDecimal)
SUPERBLOCK_FMI3_FN(fmi3GetIntervalFraction)
SUPERBLOCK_FMI3_FN(fmi3GetShiftDecimal)
SUPERBLOCK_FMI3_FN(fmi3GetShiftFraction)
SUPERBLOCK_FMI3_FN(fmi3SetIntervalDecimal)
SUPERBLOCK_FMI3_FN(fmi3SetIntervalFraction)
SUPERBLOCK_FMI3_FN(fmi3SetShiftDecimal)
SUPERBLOCK_FMI3_FN(fmi3SetShiftFraction)
SUPERBLOCK_FMI3_FN(fmi3EvaluateDiscreteStates)
SUPERBLOCK_FMI3_FN(fmi3UpdateDiscreteStates)
SUPERBLOCK_FMI3_FN(fmi3EnterContinuousTimeMode)
SUPERBLOCK_FMI3_FN(fmi3CompletedIntegratorStep)
SUPERBLOCK_FMI3_FN(fmi3SetTime)
SUPERBLOCK_FMI3_FN(fmi3SetContinuousStates)
SUPERBLOCK_FMI3_FN(fmi3GetContinuousStateDerivatives)
SUPERBLOCK_FMI3_FN(fmi3GetEventIndicators)
SUPERBLOCK_FMI3_FN(fmi3GetContinuousStates)
SUPERBLOCK_FMI3_FN(fmi3GetNominalsOfContinuousStates)
SUPERBLOCK_FMI3_FN(fmi3GetNumberOfEventIndicators)
SUPERBLOCK_FMI3_FN(fmi3GetNumberOfContinuousStates)
SUPERBLOCK_FMI3_FN(fmi3EnterStepMode)
SUPERBLOCK_FMI3_FN(fmi3GetOutputDerivatives)
SUPERBLOCK_FMI3_FN(fmi3DoStep)
SUPERBLOCK_FMI3_FN(fmi3ActivateModelPartition)
#undef SUPERBLOCK_FMI3_FN
#endif

#ifdef __cplusplus
}
#endif

#endif
