/* Runs one robofmu FMI 2.0 unit as a C importer would, on Linux (dlopen) or Windows
 * (LoadLibrary, also under Wine), so that two builds of the library can be compared bit for bit:
 * every input starts at the FMU's own start value and follows a sawtooth of amplitude AMPLITUDE
 * (exact in binary floating point, no libm call that could differ between the platforms); after
 * each step every output is printed as the 16 hex digits of its IEEE 754 bits, one step a line.
 *
 * usage: run_unit LIBRARY GUID RESOURCE_URI STEPS STEP_SIZE AMPLITUDE INPUT_VRS OUTPUT_VRS
 *   (the value references comma-separated; INPUT_VRS may be "-" for none)
 * Exits 1 when the library cannot be loaded or a call returns fmi2Error or fmi2Fatal. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <windows.h>
#define load_library(path) ((void *)LoadLibraryA(path))
#define find_symbol(library, name) ((void *)GetProcAddress((HMODULE)(library), name))
#else
#include <dlfcn.h>
#define load_library(path) dlopen(path, RTLD_NOW | RTLD_LOCAL)
#define find_symbol(library, name) dlsym(library, name)
#endif

#include "fmi2_functions.h"

enum { MAX_VARIABLES = 512, FMI2_ERROR = 3 };

static void logger(void *env, const char *name, Status status, const char *category, const char *message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "%s [%s, status %d]: ", name, category, status);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void *symbol(void *library, const char *name) {
    void *found = find_symbol(library, name);
    if (!found) {
        fprintf(stderr, "the library does not export %s\n", name);
        exit(1);
    }
    return found;
}

static void check(Status status, const char *call) {
    if (status >= FMI2_ERROR) {
        fprintf(stderr, "%s returned status %d\n", call, status);
        exit(1);
    }
}

static size_t parse_references(const char *list, unsigned *references) {
    size_t n = 0;
    const char *at = list;
    if (strcmp(list, "-") == 0) return 0;
    while (*at && n < MAX_VARIABLES) {
        char *end;
        references[n++] = (unsigned)strtoul(at, &end, 10);
        at = *end == ',' ? end + 1 : end;
        if (end == at && *at) break;
    }
    return n;
}

static void print_bits(double value) {
    unsigned long long bits;
    memcpy(&bits, &value, sizeof bits);
    printf("%08lx%08lx", (unsigned long)(bits >> 32), (unsigned long)(bits & 0xffffffffu));
}

int main(int argc, char **argv) {
    static unsigned inputs[MAX_VARIABLES], outputs[MAX_VARIABLES];
    static double start[MAX_VARIABLES], input_values[MAX_VARIABLES], output_values[MAX_VARIABLES];
    Callbacks callbacks = {logger, calloc, free, NULL, NULL};
    if (argc != 9) {
        fprintf(stderr, "usage: %s LIBRARY GUID RESOURCE_URI STEPS STEP_SIZE AMPLITUDE INPUT_VRS OUTPUT_VRS\n", argv[0]);
        return 2;
    }
    void *library = load_library(argv[1]);
    if (!library) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 1;
    }
    long steps = strtol(argv[4], NULL, 10);
    double h = strtod(argv[5], NULL), amplitude = strtod(argv[6], NULL);
    size_t n_in = parse_references(argv[7], inputs), n_out = parse_references(argv[8], outputs);

    Component c = ((Instantiate)symbol(library, "fmi2Instantiate"))("unit", 1, argv[2], argv[3], &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate returned NULL\n");
        return 1;
    }
    GetReal get_real = (GetReal)symbol(library, "fmi2GetReal");
    SetReal set_real = (SetReal)symbol(library, "fmi2SetReal");
    DoStep do_step = (DoStep)symbol(library, "fmi2DoStep");
    check(((Setup)symbol(library, "fmi2SetupExperiment"))(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
    check(((Plain)symbol(library, "fmi2EnterInitializationMode"))(c), "fmi2EnterInitializationMode");
    check(get_real(c, inputs, n_in, start), "fmi2GetReal (inputs)");
    check(((Plain)symbol(library, "fmi2ExitInitializationMode"))(c), "fmi2ExitInitializationMode");
    for (long k = 0; k < steps; k++) {
        /* A sawtooth of period 200 steps in [-amplitude, amplitude), staggered by input. */
        for (size_t i = 0; i < n_in; i++)
            input_values[i] = start[i] + amplitude * (double)((k + 37 * (long)i) % 200 - 100) / 128.0;
        check(set_real(c, inputs, n_in, input_values), "fmi2SetReal");
        check(do_step(c, (double)k * h, h, 1), "fmi2DoStep");
        check(get_real(c, outputs, n_out, output_values), "fmi2GetReal (outputs)");
        for (size_t i = 0; i < n_out; i++) {
            if (i) putchar(' ');
            print_bits(output_values[i]);
        }
        putchar('\n');
    }
    check(((Plain)symbol(library, "fmi2Terminate"))(c), "fmi2Terminate");
    ((FreeInstance)symbol(library, "fmi2FreeInstance"))(c);
    return 0;
}
