/* A small FMI 2.0 Co-Simulation host in C, for memcheck (tests/c_host.rs runs it under
 * valgrind): loads the FMU's shared library with dlopen, runs life cycles and the misuse
 * cases of handles and FMU states, and checks every status.
 *
 * Usage: host <path of the .so> <GUID> [cycles]
 * Exit status: 0 when every call returned what it should, 1 otherwise (each miss printed).
 * The library is not dlclose'd here; reload.c loads and unloads it (memcheck of the unload). */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_types.h"

enum { OK = 0, WARNING = 1, DISCARD = 2, ERROR = 3 };

static int failures = 0;
static int messages = 0;
static char last_message[4096];

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *fmt, ...) {
    (void)env; (void)name; (void)status; (void)category;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(last_message, sizeof last_message, fmt, ap);
    va_end(ap);
    messages++;
}

#define EXPECT(call, want)                                                                   \
    do {                                                                                     \
        int got_ = (call);                                                                   \
        if (got_ != (want)) {                                                                \
            fprintf(stderr, "host.c:%d: %s returned %d, expected %d (last log: %s)\n",     \
                    __LINE__, #call, got_, (want), last_message);                            \
            failures++;                                                                      \
        }                                                                                    \
    } while (0)

/* The FMI functions used, looked up by name. */
static fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
static void (*FreeInstance)(fmi2Component);
static fmi2Status (*SetDebugLogging)(fmi2Component, int, size_t, const char *const *);
static fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double);
static fmi2Status (*EnterInit)(fmi2Component);
static fmi2Status (*ExitInit)(fmi2Component);
static fmi2Status (*Terminate)(fmi2Component);
static fmi2Status (*Reset)(fmi2Component);
static fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *);
static fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
static fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const int *);
static fmi2Status (*DoStep)(fmi2Component, double, double, int);
static fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
static fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
static fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
static fmi2Status (*StateSize)(fmi2Component, fmi2FMUstate, size_t *);
static fmi2Status (*Serialize)(fmi2Component, fmi2FMUstate, char *, size_t);
static fmi2Status (*DeSerialize)(fmi2Component, const char *, size_t, fmi2FMUstate *);

static void *lib;
static void *sym(const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "host.c: %s not exported: %s\n", name, dlerror());
        exit(1);
    }
    return p;
}

static const char *guid;
static fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};

/* value references, from the variable table (docs/variables.md) */
static const fmi2ValueReference VR_ALPHA[2] = {ALPHA1_VR, ALPHA2_VR};
static const fmi2ValueReference VR_MAX_STEPS = MAX_STEPS_VR;
static const fmi2ValueReference VR_OUT = OUTPUT_VR;

static fmi2Component initialized(const char *name) {
    fmi2Component c = Instantiate(name, 1, guid, "file:///tmp/resources", &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "host.c: fmi2Instantiate failed: %s\n", last_message);
        exit(1);
    }
    const double alpha[2] = {0.4, 0.3};
    EXPECT(SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), OK);
    EXPECT(SetReal(c, VR_ALPHA, 2, alpha), OK);
    EXPECT(EnterInit(c), OK);
    EXPECT(ExitInit(c), OK);
    return c;
}

static void steps(fmi2Component c, double *t, int n) {
    for (int k = 0; k < n; k++) {
        EXPECT(DoStep(c, *t, 0.1, 1), OK);
        *t += 0.1;
    }
}

/* One life cycle, with states left for fmi2FreeInstance to free. */
static void life_cycle(int k) {
    char name[32];
    snprintf(name, sizeof name, "cycle%d", k);
    fmi2Component c = initialized(name);
    double t = 0.0, y = NAN;
    steps(c, &t, 10);
    fmi2FMUstate kept = NULL, again = NULL, freed = NULL;
    EXPECT(GetFMUstate(c, &kept), OK);
    EXPECT(GetFMUstate(c, &again), OK);
    EXPECT(GetFMUstate(c, &again), OK); /* overwrites its own state */
    EXPECT(GetFMUstate(c, &freed), OK);
    EXPECT(FreeFMUstate(c, &freed), OK);
    size_t n = 0;
    EXPECT(StateSize(c, kept, &n), OK);
    char *blob = malloc(n + 64);
    EXPECT(Serialize(c, kept, blob, n + 64), OK); /* a larger buffer is fine */
    fmi2FMUstate back = NULL;
    EXPECT(DeSerialize(c, blob, n, &back), OK);
    steps(c, &t, 5);
    EXPECT(SetFMUstate(c, back), OK);
    EXPECT(GetReal(c, &VR_OUT, 1, &y), OK);
    free(blob);
    EXPECT(Terminate(c), OK);
    FreeInstance(c); /* kept, again and back are still held: freed here */
}

static void misuse(void) {
    fmi2Component a = initialized("misuse-a");
    fmi2Component b = initialized("misuse-b");
    double t = 0.0;
    steps(a, &t, 3);

    /* freeing a state twice through a stale pointer; setting a freed state */
    fmi2FMUstate s = NULL;
    EXPECT(GetFMUstate(a, &s), OK);
    fmi2FMUstate stale = s;
    EXPECT(FreeFMUstate(a, &s), OK);
    EXPECT(FreeFMUstate(a, &stale), ERROR);
    EXPECT(Reset(a), OK);
    EXPECT(SetFMUstate(a, stale), ERROR);
    EXPECT(Reset(a), OK);

    /* junk state pointers: freed heap memory, a stack address, an odd number */
    void *block = malloc(64);
    memset(block, 0x5a, 64);
    volatile uintptr_t freed_address = (uintptr_t)block; /* kept as a number: never read */
    free(block);
    void *heap = (void *)freed_address;
    long local[8] = {0};
    fmi2FMUstate junk[3] = {heap, (fmi2FMUstate)local, (fmi2FMUstate)0x12345};
    for (int i = 0; i < 3; i++) {
        EXPECT(SetFMUstate(a, junk[i]), ERROR);
        EXPECT(Reset(a), OK);
        fmi2FMUstate j = junk[i];
        EXPECT(FreeFMUstate(a, &j), ERROR);
        EXPECT(Reset(a), OK);
    }

    /* a state of b applied to a */
    fmi2FMUstate of_b = NULL;
    EXPECT(GetFMUstate(b, &of_b), OK);
    EXPECT(SetFMUstate(a, of_b), ERROR);
    EXPECT(Reset(a), OK);

    /* a blob with one flipped bit; the intact blob in the other instance */
    size_t n = 0;
    EXPECT(StateSize(b, of_b, &n), OK);
    char *blob = malloc(n);
    EXPECT(Serialize(b, of_b, blob, n), OK);
    EXPECT(Serialize(b, of_b, blob, n - 1), ERROR);
    EXPECT(Reset(b), OK);
    blob[n / 2] ^= 0x10;
    fmi2FMUstate from_blob = NULL;
    EXPECT(DeSerialize(a, blob, n, &from_blob), ERROR);
    EXPECT(Reset(a), OK);
    blob[n / 2] ^= 0x10;
    EXPECT(DeSerialize(a, blob, n, &from_blob), OK);
    EXPECT(SetFMUstate(a, from_blob), OK);
    free(blob);

    /* an undeclared logging category: a warning, the instance goes on */
    const char *cats[2] = {"logFmiCalls", "logEvents"};
    EXPECT(SetDebugLogging(a, 1, 2, cats), WARNING);

    /* one huge step, bounded by solver.max_steps */
    const int bound = 300;
    fmi2Component h = Instantiate("huge", 1, guid, NULL, &callbacks, 0, 0);
    EXPECT(SetInteger(h, &VR_MAX_STEPS, 1, &bound), OK);
    EXPECT(EnterInit(h), OK);
    EXPECT(ExitInit(h), OK);
    EXPECT(DoStep(h, 0.0, 1e6, 1), DISCARD);
    EXPECT(strstr(last_message, "solver.max_steps = 300") != NULL, 1);
    FreeInstance(h);

    /* freed and junk instance handles */
    fmi2Component gone = Instantiate("gone", 1, guid, NULL, &callbacks, 0, 0);
    FreeInstance(gone);
    EXPECT(DoStep(gone, 0.0, 0.1, 1), ERROR);
    EXPECT(Reset(gone), ERROR);
    FreeInstance(gone);
    EXPECT(Reset((fmi2Component)local), ERROR);
    EXPECT(Terminate((fmi2Component)heap), ERROR);
    FreeInstance((fmi2Component)local);
    FreeInstance(NULL);

    FreeInstance(a); /* from_blob still held */
    FreeInstance(b); /* of_b still held */
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s <library.so> <GUID> [cycles]\n", argv[0]);
        return 2;
    }
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "host.c: dlopen: %s\n", dlerror());
        return 1;
    }
    guid = argv[2];
    int cycles = argc > 3 ? atoi(argv[3]) : 3;
    Instantiate = sym("fmi2Instantiate");
    FreeInstance = sym("fmi2FreeInstance");
    SetDebugLogging = sym("fmi2SetDebugLogging");
    SetupExperiment = sym("fmi2SetupExperiment");
    EnterInit = sym("fmi2EnterInitializationMode");
    ExitInit = sym("fmi2ExitInitializationMode");
    Terminate = sym("fmi2Terminate");
    Reset = sym("fmi2Reset");
    GetReal = sym("fmi2GetReal");
    SetReal = sym("fmi2SetReal");
    SetInteger = sym("fmi2SetInteger");
    DoStep = sym("fmi2DoStep");
    GetFMUstate = sym("fmi2GetFMUstate");
    SetFMUstate = sym("fmi2SetFMUstate");
    FreeFMUstate = sym("fmi2FreeFMUstate");
    StateSize = sym("fmi2SerializedFMUstateSize");
    Serialize = sym("fmi2SerializeFMUstate");
    DeSerialize = sym("fmi2DeSerializeFMUstate");
    for (int k = 0; k < cycles; k++)
        life_cycle(k);
    misuse();
    printf("host: %d life cycles and the misuse cases, %d log messages, %d failures\n", cycles, messages, failures);
    return failures ? 1 : 0;
}
