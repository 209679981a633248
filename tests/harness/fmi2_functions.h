/* The FMI 2.0 types and function pointer types the C harnesses call robofmu's library through
 * (fmi2FunctionTypes.h, reduced to what they use). */
#ifndef FMI2_FUNCTIONS_H
#define FMI2_FUNCTIONS_H
#include <stddef.h>

typedef void *Component;
typedef void *FmuState;
typedef int Status;
typedef void (*Logger)(void *, const char *, Status, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void *step_finished;
    void *environment;
} Callbacks;

typedef Component (*Instantiate)(const char *, int, const char *, const char *, const Callbacks *, int, int);
typedef void (*FreeInstance)(Component);
typedef Status (*Setup)(Component, int, double, double, int, double);
typedef Status (*Plain)(Component);
typedef Status (*DoStep)(Component, double, double, int);
/* fmi2GetReal and fmi2SetReal (the values const for Set). */
typedef Status (*GetReal)(Component, const unsigned *, size_t, double *);
typedef Status (*SetReal)(Component, const unsigned *, size_t, const double *);
#endif
