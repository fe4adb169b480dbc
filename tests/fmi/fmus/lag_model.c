#include "lag_model.h"

#include <math.h>
#include <signal.h>
#include <unistd.h>

/* Bounds the work of one doStep: with reset = true a crossing comes every
 * -tau*ln(1 - level/u) seconds, which a small tau makes arbitrarily often. */
#define LAG_MAX_EVENTS_PER_STEP 100000

#if defined(LAG_CRASH) || defined(LAG_HANG)
#define LAG_HAS_TRIP 1
#else
#define LAG_HAS_TRIP 0
#endif

/* Communication points are sums of steps: 15 * 0.1 is not 1.5. */
static bool reached(double t, double when) { return t >= when - 1e-10 * fmax(1.0, fabs(when)); }

void lagInit(LagModel* m) {
  m->phase = LAG_INSTANTIATED;
  m->time = 0.0;
  m->u = 0.0;
  m->tau = 1.0;
  m->k = 2.0;
  m->level = 0.5;
  m->x0 = 0.0;
  m->t_event = 1.5;
  m->trip_time = 1.0;
  m->reset = false;
  for (int i = 0; i < LAG_ARRAY_SIZE; ++i) m->v[i] = i + 1.0;
  m->x = m->x0;
  m->count = 0;
  m->late = false;
  m->above = false;
}

static bool fixedSettable(const LagModel* m, const char** why) {
  if (m->phase == LAG_INSTANTIATED || m->phase == LAG_INIT) return true;
  *why = "a fixed parameter can only be set before the end of initialization";
  return false;
}

bool lagSetReal(LagModel* m, unsigned vr, double value, const char** why) {
  if (!isfinite(value)) {
    *why = "the value is not finite";
    return false;
  }
  switch (vr) {
    case VR_U:
      m->u = value;
      return true;
    case VR_K:
      m->k = value;
      return true;
    case VR_TAU:
      if (!fixedSettable(m, why)) return false;
      if (!(value > 0.0)) {
        *why = "tau must be > 0";
        return false;
      }
      m->tau = value;
      return true;
    case VR_LEVEL:
      if (!fixedSettable(m, why)) return false;
      m->level = value;
      return true;
    case VR_X0:
      if (!fixedSettable(m, why)) return false;
      m->x0 = value;
      m->x = value;
      return true;
    case VR_T_EVENT:
      if (!fixedSettable(m, why)) return false;
      m->t_event = value;
      return true;
#if LAG_HAS_TRIP
    case VR_TRIP_TIME:
      if (!fixedSettable(m, why)) return false;
      m->trip_time = value;
      return true;
#endif
    case VR_TIME:
    case VR_X:
    case VR_DER_X:
    case VR_Y:
    case VR_W:
    case VR_Z:
      *why = "the variable is not settable (an output, a state or the time)";
      return false;
    default:
      *why = "no Float64 variable has this value reference";
      return false;
  }
}

bool lagGetReal(const LagModel* m, unsigned vr, double* value, const char** why) {
  switch (vr) {
    case VR_TIME: *value = m->time; return true;
    case VR_U: *value = m->u; return true;
    case VR_X:
    case VR_Y: *value = m->x; return true;
    case VR_DER_X: *value = lagDerivative(m); return true;
    case VR_W: *value = m->k * m->u; return true;
    case VR_Z: *value = lagIndicator(m); return true;
    case VR_TAU: *value = m->tau; return true;
    case VR_K: *value = m->k; return true;
    case VR_LEVEL: *value = m->level; return true;
    case VR_X0: *value = m->x0; return true;
    case VR_T_EVENT: *value = m->t_event; return true;
#if LAG_HAS_TRIP
    case VR_TRIP_TIME: *value = m->trip_time; return true;
#endif
    default:
      *why = "no Float64 variable has this value reference";
      return false;
  }
}

bool lagSetInt(LagModel* m, unsigned vr, int value, const char** why) {
  (void)m;
  (void)value;
  *why = vr == VR_COUNT ? "count is an output, not settable" : "no Int32 variable has this value reference";
  return false;
}

bool lagGetInt(const LagModel* m, unsigned vr, int* value, const char** why) {
  if (vr == VR_COUNT) {
    *value = m->count;
    return true;
  }
  *why = "no Int32 variable has this value reference";
  return false;
}

bool lagSetBool(LagModel* m, unsigned vr, bool value, const char** why) {
  if (vr == VR_RESET) {
    if (!fixedSettable(m, why)) return false;
    m->reset = value;
    return true;
  }
  *why = vr == VR_LATE ? "late is an output, not settable" : "no Boolean variable has this value reference";
  return false;
}

bool lagGetBool(const LagModel* m, unsigned vr, bool* value, const char** why) {
  switch (vr) {
    case VR_LATE: *value = m->late; return true;
    case VR_RESET: *value = m->reset; return true;
    default:
      *why = "no Boolean variable has this value reference";
      return false;
  }
}

bool lagExitInit(LagModel* m, const char** why) {
  if (m->reset && !(m->level > 0.0)) {
    *why = "reset = true needs level > 0 (x is reset to 0, below the level)";
    return false;
  }
  m->x = m->x0;
  m->above = lagIndicator(m) > 0.0;
  m->count = 0;
  m->late = reached(m->time, m->t_event);
  m->phase = LAG_RUNNING;
  return true;
}

size_t lagElements(unsigned vr) {
#ifdef LAG_ARRAY
  if (vr == VR_V || vr == VR_KV) return LAG_ARRAY_SIZE;
#endif
  double unused;
  const char* why;
  LagModel probe;
  lagInit(&probe);
  return lagGetReal(&probe, vr, &unused, &why) ? 1 : 0;
}

bool lagSetElement(LagModel* m, unsigned vr, size_t element, double value, const char** why) {
#ifdef LAG_ARRAY
  if (vr == VR_V) {
    if (!isfinite(value)) {
      *why = "the value is not finite";
      return false;
    }
    m->v[element] = value;
    return true;
  }
  if (vr == VR_KV) {
    *why = "the variable is not settable (an output)";
    return false;
  }
#endif
  (void)element;
  return lagSetReal(m, vr, value, why);
}

bool lagGetElement(const LagModel* m, unsigned vr, size_t element, double* value, const char** why) {
#ifdef LAG_ARRAY
  if (vr == VR_V) {
    *value = m->v[element];
    return true;
  }
  if (vr == VR_KV) {
    *value = m->k * m->v[element];
    return true;
  }
#endif
  (void)element;
  return lagGetReal(m, vr, value, why);
}

void lagSetTime(LagModel* m, double t) {
  lagTrip(m, t);
  m->time = t;
}

double lagDerivative(const LagModel* m) { return (m->u - m->x) / m->tau; }

double lagIndicator(const LagModel* m) { return m->x - m->level; }

bool lagEventUpdate(LagModel* m) {
  bool now_above = lagIndicator(m) > 0.0;
  bool was_reset = false;
  if (now_above && !m->above) {
    ++m->count;
    if (m->reset) {
      m->x = 0.0;
      now_above = false;
      was_reset = true;
    }
  }
  m->above = now_above;
  m->late = reached(m->time, m->t_event);
  return was_reset;
}

bool lagNextTimeEvent(const LagModel* m, double* t) {
  if (m->late) return false;
  *t = m->t_event;
  return true;
}

bool lagDoStep(LagModel* m, double t_end, const char** why) {
  lagTrip(m, t_end);
  long events = 0;
  while (m->time < t_end) {
    const double h = t_end - m->time, u = m->u, x = m->x;
    /* x(t + s) = u + (x - u) exp(-s / tau): it reaches the level at s = -tau ln(ratio). */
    double s = -1.0;
    const bool toward = m->above ? u < m->level : u > m->level;
    if (toward && x != u) {
      const double ratio = (m->level - u) / (x - u);
      if (ratio > 0.0 && ratio <= 1.0) s = -m->tau * log(ratio);
    }
    if (s >= 0.0 && s <= h) {
      if (++events > LAG_MAX_EVENTS_PER_STEP) {
        *why = "more than 100000 level crossings in one step";
        return false;
      }
      m->time += s;
      m->x = m->level;
      if (m->above) {
        m->above = false;
      } else {
        ++m->count;
        m->above = true;
        if (m->reset) {
          m->x = 0.0;
          m->above = false;
        }
      }
      continue;
    }
    m->x = u + (x - u) * exp(-h / m->tau);
    m->time = t_end;
  }
  m->time = t_end;
  m->late = reached(t_end, m->t_event);
  return true;
}

void lagTrip(const LagModel* m, double t) {
#if defined(LAG_CRASH)
  if (m->phase == LAG_RUNNING && reached(t, m->trip_time)) {
    signal(SIGSEGV, SIG_DFL); /* also a sanitizer's handler: the process dies by the signal */
    raise(SIGSEGV);
  }
#elif defined(LAG_HANG)
  if (m->phase == LAG_RUNNING && reached(t, m->trip_time))
    for (;;) sleep(1000);
#else
  (void)m;
  (void)t;
#endif
}
