/* A deliberately faulty FMI 2.0 Co-Simulation FMU for tests/isolation.rs: the output y
 * follows the input u a step late, until the step from FAULT_TIME, where it fails as
 * FAULT says (compile with -DFAULT=n):
 *   1 SEGFAULT  fmi2DoStep writes through a null pointer
 *   2 ABORT     fmi2Instantiate calls abort()
 *   3 HANG      fmi2DoStep loops forever
 *   4 NAN       fmi2DoStep makes y NaN and returns fmi2OK
 *   5 ALLOCATE  fmi2DoStep allocates (and touches) memory without bound
 * Before it fails, it logs what it is about to do, as an FMU would log its last words. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#define SEGFAULT 1
#define ABORT 2
#define HANG 3
#define NAN_OUTPUT 4
#define ALLOCATE 5
#define FAULT_TIME 0.05

#include "fmi2_functions.h"

typedef Component fmi2Component;
typedef Status fmi2Status;
enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal };

typedef struct {
    Callbacks callbacks;
    char name[64];
    double u, y;
} Instance;

static void say(Instance *m, const char *message) {
    m->callbacks.logger(m->callbacks.environment, m->name, fmi2OK, "logAll", "%s", message);
}

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }

fmi2Component fmi2Instantiate(const char *name, int type, const char *guid, const char *resources,
                              const Callbacks *callbacks, int visible, int logging) {
    Instance *m = calloc(1, sizeof(Instance));
    m->callbacks = *callbacks;
    strncpy(m->name, name, sizeof m->name - 1);
    if (FAULT == ABORT) {
        say(m, "fmi2Instantiate: the licence server cannot be reached; aborting");
        abort();
    }
    return m;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetDebugLogging(fmi2Component c, int on, size_t n, const char *const *categories) { return fmi2OK; }
fmi2Status fmi2SetupExperiment(fmi2Component c, int tolerance_defined, double tolerance, double start,
                               int stop_defined, double stop) { return fmi2OK; }
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) {
    Instance *m = c;
    m->u = m->y = 0;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const unsigned *vr, size_t n, double *values) {
    Instance *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == 1) values[k] = m->u;
        else if (vr[k] == 2) values[k] = m->y;
        else return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const unsigned *vr, size_t n, const double *values) {
    Instance *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == 1) m->u = values[k];
        else return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const unsigned *vr, size_t n, int *values) { return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2SetInteger(fmi2Component c, const unsigned *vr, size_t n, const int *values) { return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetBoolean(fmi2Component c, const unsigned *vr, size_t n, int *values) { return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2SetBoolean(fmi2Component c, const unsigned *vr, size_t n, const int *values) { return n ? fmi2Error : fmi2OK; }

fmi2Status fmi2DoStep(fmi2Component c, double t, double h, int no_set_prior_state) {
    Instance *m = c;
    if (t >= FAULT_TIME - 1e-12) {
        if (FAULT == SEGFAULT) {
            say(m, "fmi2DoStep: following a stale pointer");
            *(volatile int *)0 = 1;
        } else if (FAULT == HANG) {
            say(m, "fmi2DoStep: waiting for a convergence that never comes");
            for (volatile int spin = 0;; spin++) {
            }
        } else if (FAULT == NAN_OUTPUT) {
            say(m, "fmi2DoStep: the norm is zero; dividing by it");
            m->y = NAN;
            return fmi2OK;
        } else if (FAULT == ALLOCATE) {
            say(m, "fmi2DoStep: caching every step, forever");
            for (;;) {
                size_t size = 16 << 20;
                char *block = malloc(size);
                memset(block, 1, size); /* a null block, once the limit is reached, faults */
            }
        }
    }
    m->y = m->u;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) { return fmi2Error; }
