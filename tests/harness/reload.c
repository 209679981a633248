/* Loads and unloads robofmu's library LOADS times, each time through one fmi2Instantiate
 * that its panic guard refuses (fmuType Model Exchange), for valgrind to count what each
 * load leaves behind.
 * usage: reload LIBRARY LOADS */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, int);
    void *environment;
} Callbacks;

typedef void *(*Instantiate)(const char *, int, const char *, const char *, const Callbacks *, int, int);

static void quiet(void *env, const char *name, int status, const char *category, const char *message, ...) {
    (void)env, (void)name, (void)status, (void)category, (void)message;
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s LIBRARY LOADS\n", argv[0]);
        return 2;
    }
    Callbacks callbacks = {quiet, calloc, free, NULL, NULL};
    for (int k = 0; k < atoi(argv[2]); k++) {
        void *library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
        if (!library) {
            fprintf(stderr, "%s\n", dlerror());
            return 2;
        }
        Instantiate instantiate = (Instantiate)dlsym(library, "fmi2Instantiate");
        if (instantiate(argv[0], 0, "guid", "file:///nowhere", &callbacks, 0, 0) != NULL) {
            fprintf(stderr, "a Model Exchange instance was made\n");
            return 2;
        }
        dlclose(library);
    }
    return 0;
}
