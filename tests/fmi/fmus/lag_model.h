/* The test FMUs' model, shared by the FMI 2 and FMI 3 entry points (lag_fmi2.c, lag_fmi3.c).
 *
 *   x' = (u - x) / tau,  x(t0) = x0        one continuous state
 *   y = x                                  output, no feedthrough
 *   w = k * u                              output, feedthrough
 *   z = x - level                          the event indicator
 *   count                                  Integer output: upward crossings of z (from <= 0 to > 0);
 *                                          with reset = true, x := 0 at each of them
 *   late = (t >= t_event)                  Boolean output, set by a time event
 *
 * Co-simulation integrates exactly (u held over the step), crossings and the time event included,
 * so its outputs are the analytic solution. Variants (compile definitions): LAG_CRASH raises
 * SIGSEGV, LAG_HANG sleeps forever, once the time reaches the parameter trip_time; LAG_ONCE refuses
 * a second live instance in the process (canBeInstantiatedOnlyOncePerProcess); LAG_ARRAY (FMI 3
 * only) adds an array input v[3] (start 1 2 3) and an array output kv = k * v (feedthrough).
 *
 * Call order: lagInit, lagSetReal/lagSetInt/lagSetBool (parameters, inputs), lagExitInit, then
 * per step lagDoStep (co-simulation) or lagSetTime/lagSetState/lagDerivative/lagEventUpdate (model
 * exchange). */
#ifndef SUPERBLOCK_TEST_LAG_MODEL_H
#define SUPERBLOCK_TEST_LAG_MODEL_H

#include <stdbool.h>
#include <stddef.h>

/* Value references: one numbering for FMI 2 and FMI 3 (unique across types). */
enum {
  VR_TIME = 0,
  VR_U = 1,
  VR_X = 2,
  VR_DER_X = 3,
  VR_Y = 4,
  VR_W = 5,
  VR_COUNT = 6,
  VR_LATE = 7,
  VR_Z = 8,
  VR_TAU = 10,
  VR_K = 11,
  VR_LEVEL = 12,
  VR_X0 = 13,
  VR_T_EVENT = 14,
  VR_RESET = 15,
  VR_TRIP_TIME = 16,
  VR_V = 17,
  VR_KV = 18
};

#define LAG_ARRAY_SIZE 3

typedef enum { LAG_INSTANTIATED, LAG_INIT, LAG_RUNNING, LAG_TERMINATED } LagPhase;

typedef struct {
  LagPhase phase;
  double time;
  double u, x;
  double v[LAG_ARRAY_SIZE];
  double tau, k, level, x0, t_event, trip_time;
  bool reset;
  int count;
  bool late;
  bool above; /* z > 0 at the last event */
} LagModel;

/* Writes into `why` (a static string) what is wrong when a call returns false. */
void lagInit(LagModel* m);
bool lagSetReal(LagModel* m, unsigned vr, double value, const char** why);
bool lagGetReal(const LagModel* m, unsigned vr, double* value, const char** why);
bool lagSetInt(LagModel* m, unsigned vr, int value, const char** why);
bool lagGetInt(const LagModel* m, unsigned vr, int* value, const char** why);
bool lagSetBool(LagModel* m, unsigned vr, bool value, const char** why);
bool lagGetBool(const LagModel* m, unsigned vr, bool* value, const char** why);
bool lagExitInit(LagModel* m, const char** why);

/* Elements of a Float64 variable: LAG_ARRAY_SIZE for v and kv (LAG_ARRAY), else 1; 0: no such
 * variable. Array elements are set and read one at a time (`element` < lagElements). */
size_t lagElements(unsigned vr);
bool lagSetElement(LagModel* m, unsigned vr, size_t element, double value, const char** why);
bool lagGetElement(const LagModel* m, unsigned vr, size_t element, double* value, const char** why);

/* Model exchange. */
void lagSetTime(LagModel* m, double t);
double lagDerivative(const LagModel* m);
double lagIndicator(const LagModel* m);
/* The event iteration's one pass: returns whether x was reset. */
bool lagEventUpdate(LagModel* m);
/* Whether a time event is still ahead, and when. */
bool lagNextTimeEvent(const LagModel* m, double* t);

/* Co-simulation: advances from m->time to t_end exactly; false (with `why`) on too many events. */
bool lagDoStep(LagModel* m, double t_end, const char** why);

/* The crash/hang variants' trip, called with each time the importer gives. */
void lagTrip(const LagModel* m, double t);

#endif
