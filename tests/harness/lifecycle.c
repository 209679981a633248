/* The whole life of robofmu FMUs through dlopen, as an importer would live it, for
 * valgrind: instantiate, set up, initialize, step, read every output, save, serialize,
 * deserialize and restore the state, reset, initialize again, terminate, free. With
 * --threads N, N threads live it at once, each on its own instances (for helgrind).
 *
 * usage: lifecycle [--threads N] [--cycles K] [--steps S] UNPACKED_FMU_DIR...
 * Exits 1 when a call returns fmi2Error or fmi2Fatal. */
#include <dlfcn.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>

#include "fmi2_functions.h"

typedef Status (*GetState)(Component, FmuState *);
typedef Status (*SetState)(Component, FmuState);
typedef Status (*FreeState)(Component, FmuState *);
typedef Status (*StateSize)(Component, FmuState, size_t *);
typedef Status (*Serialize)(Component, FmuState, char *, size_t);
typedef Status (*Deserialize)(Component, const char *, size_t, FmuState *);

typedef struct {
    char guid[128], uri[4200];
    Instantiate instantiate;
    FreeInstance free_instance;
    Setup setup;
    Plain enter, exit, terminate, reset;
    DoStep step;
    GetReal get_real;
    GetState get_state;
    SetState set_state;
    FreeState free_state;
    StateSize state_size;
    Serialize serialize;
    Deserialize deserialize;
} Fmu;

static int cycles = 5, steps = 100, threads = 1;
static pthread_mutex_t log_lock = PTHREAD_MUTEX_INITIALIZER;

static void logger(void *env, const char *name, Status status, const char *category, const char *message, ...) {
    (void)env;
    (void)category;
    if (status < 3) return;
    pthread_mutex_lock(&log_lock);
    va_list args;
    va_start(args, message);
    fprintf(stderr, "%s: ", name);
    vfprintf(stderr, message, args);
    fprintf(stderr, "\n");
    va_end(args);
    pthread_mutex_unlock(&log_lock);
}

static void *symbol(void *library, const char *name) {
    void *f = dlsym(library, name);
    if (!f) {
        fprintf(stderr, "missing %s\n", name);
        exit(1);
    }
    return f;
}

static void load(Fmu *fmu, const char *dir) {
    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    FILE *file = fopen(path, "r");
    if (!file) {
        perror(path);
        exit(1);
    }
    static char text[1 << 20];
    size_t length = fread(text, 1, sizeof text - 1, file);
    text[length] = 0;
    fclose(file);
    char *guid = strstr(text, "guid=\"");
    if (!guid) exit(1);
    guid += 6;
    size_t n = strcspn(guid, "\"");
    memcpy(fmu->guid, guid, n);
    fmu->guid[n] = 0;
    snprintf(fmu->uri, sizeof fmu->uri, "file://%s/resources", dir);
    snprintf(path, sizeof path, "%s/binaries/linux64", dir);
    DIR *binaries = opendir(path);
    struct dirent *entry;
    char library_path[4400] = "";
    while (binaries && (entry = readdir(binaries)))
        if (strstr(entry->d_name, ".so")) snprintf(library_path, sizeof library_path, "%s/%s", path, entry->d_name);
    if (binaries) closedir(binaries);
    void *library = dlopen(library_path, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "%s\n", dlerror());
        exit(1);
    }
    fmu->instantiate = (Instantiate)symbol(library, "fmi2Instantiate");
    fmu->free_instance = (FreeInstance)symbol(library, "fmi2FreeInstance");
    fmu->setup = (Setup)symbol(library, "fmi2SetupExperiment");
    fmu->enter = (Plain)symbol(library, "fmi2EnterInitializationMode");
    fmu->exit = (Plain)symbol(library, "fmi2ExitInitializationMode");
    fmu->terminate = (Plain)symbol(library, "fmi2Terminate");
    fmu->reset = (Plain)symbol(library, "fmi2Reset");
    fmu->step = (DoStep)symbol(library, "fmi2DoStep");
    fmu->get_real = (GetReal)symbol(library, "fmi2GetReal");
    fmu->get_state = (GetState)symbol(library, "fmi2GetFMUstate");
    fmu->set_state = (SetState)symbol(library, "fmi2SetFMUstate");
    fmu->free_state = (FreeState)symbol(library, "fmi2FreeFMUstate");
    fmu->state_size = (StateSize)symbol(library, "fmi2SerializedFMUstateSize");
    fmu->serialize = (Serialize)symbol(library, "fmi2SerializeFMUstate");
    fmu->deserialize = (Deserialize)symbol(library, "fmi2DeSerializeFMUstate");
}

#define CHECK(call)                                                              \
    do {                                                                         \
        Status s_ = (call);                                                      \
        if (s_ > 1) {                                                            \
            fprintf(stderr, "%s returned %d (%s)\n", #call, s_, fmu->uri);       \
            return 1;                                                            \
        }                                                                        \
    } while (0)

static int initialize(const Fmu *fmu, Component c) {
    CHECK(fmu->setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(fmu->enter(c));
    CHECK(fmu->exit(c));
    return 0;
}

static int live(const Fmu *fmu, const char *name) {
    Callbacks callbacks = {logger, calloc, free, NULL, NULL};
    unsigned references[64];
    double values[64];
    for (unsigned k = 0; k < 64; k++) references[k] = k;
    for (int cycle = 0; cycle < cycles; cycle++) {
        Component c = fmu->instantiate(name, 1, fmu->guid, fmu->uri, &callbacks, 0, 0);
        if (!c) return 1;
        if (initialize(fmu, c)) return 1;
        FmuState saved = NULL;
        for (int k = 0; k < steps; k++) {
            CHECK(fmu->step(c, k * 1e-3, 1e-3, 1));
            CHECK(fmu->get_real(c, references, 8, values));
            if (k == steps / 2) CHECK(fmu->get_state(c, &saved));
        }
        size_t size = 0;
        CHECK(fmu->state_size(c, saved, &size));
        char *bytes = malloc(size);
        CHECK(fmu->serialize(c, saved, bytes, size));
        FmuState restored = NULL;
        CHECK(fmu->deserialize(c, bytes, size, &restored));
        free(bytes);
        CHECK(fmu->set_state(c, restored));
        CHECK(fmu->step(c, (steps / 2 + 1) * 1e-3, 1e-3, 1));
        CHECK(fmu->free_state(c, &restored));
        CHECK(fmu->free_state(c, &saved));
        CHECK(fmu->reset(c));
        if (initialize(fmu, c)) return 1;
        CHECK(fmu->step(c, 0.0, 1e-3, 1));
        CHECK(fmu->terminate(c));
        fmu->free_instance(c);
    }
    return 0;
}

static Fmu *fmus;
static int fmu_count;

static void *thread_main(void *arg) {
    long id = (long)arg;
    char name[64];
    for (int f = 0; f < fmu_count; f++) {
        snprintf(name, sizeof name, "thread%ld-fmu%d", id, f);
        if (live(&fmus[f], name)) return (void *)1;
    }
    return NULL;
}

int main(int argc, char **argv) {
    int first = 1;
    while (first < argc && strncmp(argv[first], "--", 2) == 0) {
        int *target = !strcmp(argv[first], "--threads") ? &threads
                      : !strcmp(argv[first], "--cycles") ? &cycles
                      : !strcmp(argv[first], "--steps")  ? &steps
                                                         : NULL;
        if (!target || first + 1 >= argc) {
            fprintf(stderr, "usage: %s [--threads N] [--cycles K] [--steps S] UNPACKED_FMU_DIR...\n", argv[0]);
            return 2;
        }
        *target = atoi(argv[first + 1]);
        first += 2;
    }
    fmu_count = argc - first;
    fmus = calloc(fmu_count, sizeof *fmus);
    for (int f = 0; f < fmu_count; f++) load(&fmus[f], argv[first + f]);
    pthread_t *ids = calloc(threads, sizeof *ids);
    for (long t = 0; t < threads; t++) pthread_create(&ids[t], NULL, thread_main, (void *)t);
    int failed = 0;
    for (int t = 0; t < threads; t++) {
        void *result;
        pthread_join(ids[t], &result);
        failed |= result != NULL;
    }
    free(ids);
    free(fmus);
    printf("%d thread(s) x %d FMU(s) x %d cycle(s) x %d steps: %s\n", threads, fmu_count, cycles, steps,
           failed ? "FAILED" : "ok");
    return failed;
}
