/* A C host of the FMI 3.0 Co-Simulation interface: loads the FMU's binary with dlopen and
 * runs, `runs` times, a life cycle that leaves FMU states for fmi3FreeInstance to free, with
 * the misuse cases of tests/c_api_fmi3.rs and tests/python/test_fmi3.py (a stale, a junk
 * state handle, a flipped bit in a blob, a Boolean byte of 2, wrong nValues, a failed step
 * undone, functions not provided, other interface types, a wrong token, junk instance
 * handles). Run under valgrind memcheck by tests/c_host_fmi3.rs.
 *
 * Usage: host_fmi3 LIBRARY TOKEN [RUNS]. The value references come from the compiler's -D
 * options (the variable table). Types as in fmi3PlatformTypes.h / fmi3FunctionTypes.h
 * (v3.0.2): fmi3Boolean is C's bool, fmi3Status an int-sized enum. */
#include <dlfcn.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi3Instance;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef int fmi3Status;
typedef void (*fmi3LogMessageCallback)(void *, fmi3Status, const char *, const char *);

enum { OK = 0, WARNING = 1, DISCARD = 2, ERROR = 3 };

static int failures = 0;
static int errors_logged = 0;

#define EXPECT(cond, what) do { if (!(cond)) { fprintf(stderr, "FAIL: %s (line %d)\n", what, __LINE__); failures++; } } while (0)

static void log_message(void *env, fmi3Status status, const char *category, const char *message) {
    (void)env;
    (void)category;
    if (status == ERROR) errors_logged++;
    if (message == NULL) failures++;
}

/* The functions used, by name. */
static void *lib;
static void *sym(const char *name) {
    void *p = dlsym(lib, name);
    if (!p) { fprintf(stderr, "missing symbol %s\n", name); exit(2); }
    return p;
}

typedef fmi3Instance (*instantiate_cs_t)(const char *, const char *, const char *, bool, bool, bool, bool,
                                          const fmi3ValueReference *, size_t, void *, fmi3LogMessageCallback, void *);
typedef fmi3Instance (*instantiate_me_t)(const char *, const char *, const char *, bool, bool, void *, fmi3LogMessageCallback);
typedef void (*free_instance_t)(fmi3Instance);
typedef fmi3Status (*enter_init_t)(fmi3Instance, bool, double, double, bool, double);
typedef fmi3Status (*inst_t)(fmi3Instance);
typedef fmi3Status (*do_step_t)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *);
typedef fmi3Status (*get_f64_t)(fmi3Instance, const fmi3ValueReference *, size_t, double *, size_t);
typedef fmi3Status (*set_f64_t)(fmi3Instance, const fmi3ValueReference *, size_t, const double *, size_t);
typedef fmi3Status (*set_i32_t)(fmi3Instance, const fmi3ValueReference *, size_t, const int32_t *, size_t);
typedef fmi3Status (*get_bool_t)(fmi3Instance, const fmi3ValueReference *, size_t, bool *, size_t);
typedef fmi3Status (*set_bool_t)(fmi3Instance, const fmi3ValueReference *, size_t, const uint8_t *, size_t);
typedef fmi3Status (*get_state_t)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*set_state_t)(fmi3Instance, fmi3FMUState);
typedef fmi3Status (*state_size_t)(fmi3Instance, fmi3FMUState, size_t *);
typedef fmi3Status (*serialize_t)(fmi3Instance, fmi3FMUState, uint8_t *, size_t);
typedef fmi3Status (*deserialize_t)(fmi3Instance, const uint8_t *, size_t, fmi3FMUState *);
typedef fmi3Status (*set_time_t)(fmi3Instance, double);

static int life_cycle(const char *token) {
    instantiate_cs_t instantiate = (instantiate_cs_t)sym("fmi3InstantiateCoSimulation");
    instantiate_me_t instantiate_me = (instantiate_me_t)sym("fmi3InstantiateModelExchange");
    free_instance_t free_instance = (free_instance_t)sym("fmi3FreeInstance");
    enter_init_t enter_init = (enter_init_t)sym("fmi3EnterInitializationMode");
    inst_t exit_init = (inst_t)sym("fmi3ExitInitializationMode");
    inst_t terminate = (inst_t)sym("fmi3Terminate");
    inst_t reset = (inst_t)sym("fmi3Reset");
    inst_t enter_event_mode = (inst_t)sym("fmi3EnterEventMode");
    do_step_t do_step = (do_step_t)sym("fmi3DoStep");
    get_f64_t get_f64 = (get_f64_t)sym("fmi3GetFloat64");
    set_f64_t set_f64 = (set_f64_t)sym("fmi3SetFloat64");
    set_i32_t set_i32 = (set_i32_t)sym("fmi3SetInt32");
    get_bool_t get_bool = (get_bool_t)sym("fmi3GetBoolean");
    set_bool_t set_bool = (set_bool_t)sym("fmi3SetBoolean");
    get_state_t get_state = (get_state_t)sym("fmi3GetFMUState");
    set_state_t set_state = (set_state_t)sym("fmi3SetFMUState");
    get_state_t free_state = (get_state_t)sym("fmi3FreeFMUState");
    state_size_t state_size = (state_size_t)sym("fmi3SerializedFMUStateSize");
    serialize_t serialize = (serialize_t)sym("fmi3SerializeFMUState");
    deserialize_t deserialize = (deserialize_t)sym("fmi3DeserializeFMUState");
    set_time_t set_time = (set_time_t)sym("fmi3SetTime");

    EXPECT(instantiate("x", "{wrong}", NULL, false, false, false, false, NULL, 0, NULL, log_message, NULL) == NULL, "a wrong token");
    EXPECT(instantiate_me("x", token, NULL, false, false, NULL, log_message) == NULL, "Model Exchange");
    fmi3Instance c = instantiate("host", token, "/tmp/", false, true, false, false, NULL, 0, NULL, log_message, NULL);
    EXPECT(c != NULL, "instantiate");
    if (!c) return 1;
    const fmi3ValueReference alpha[2] = {ALPHA1_VR, ALPHA2_VR}, out[2] = {0, OUTPUT_VR}, flag = BOOL_VR;
    const double a[2] = {0.3, 0.3};
    EXPECT(set_f64(c, alpha, 2, a, 2) == OK, "set alpha");
    EXPECT(enter_init(c, true, 1e-6, 0.0, false, 0.0) == OK, "enter init");
    EXPECT(exit_init(c) == OK, "exit init");
    bool ev = true, term = true, early = true, b = true;
    double last = -1.0, t = 0.0, v[2] = {0, 0};
    for (int k = 0; k < 20; k++) {
        EXPECT(do_step(c, t, 0.1, true, &ev, &term, &early, &last) == OK, "step");
        EXPECT(!ev && !term && !early, "out-arguments");
        t = last;
    }
    EXPECT(get_f64(c, out, 2, v, 2) == OK && v[0] == t && v[1] > 0.0, "time and ship.u after 20 steps");
    EXPECT(get_bool(c, &flag, 1, &b, 1) == OK, "get a Boolean");
    /* FMU states: s1 and s3 left for fmi3FreeInstance, s2 freed, then used stale */
    fmi3FMUState s1 = NULL, s2 = NULL, s3 = NULL, stale;
    EXPECT(get_state(c, &s1) == OK && get_state(c, &s2) == OK, "get states");
    size_t n = 0;
    EXPECT(state_size(c, s1, &n) == OK && n > 0, "state size");
    uint8_t *blob = malloc(n);
    EXPECT(serialize(c, s1, blob, n) == OK, "serialize");
    EXPECT(deserialize(c, blob, n, &s3) == OK, "deserialize");
    blob[n / 2] ^= 0x04;
    fmi3FMUState s4 = NULL;
    EXPECT(deserialize(c, blob, n, &s4) == ERROR && s4 == NULL, "a flipped bit refused");
    free(blob);
    EXPECT(set_state(c, s3) == OK, "set a deserialized state (recovers from the error)");
    stale = s2;
    EXPECT(free_state(c, &s2) == OK && s2 == NULL, "free a state");
    EXPECT(set_state(c, stale) == ERROR, "a freed state refused");
    EXPECT(set_state(c, (fmi3FMUState)(uintptr_t)0xdeadbeef) == ERROR, "a junk state refused");
    EXPECT(set_state(c, s1) == OK, "back to s1");
    /* refusals, each followed by a restore */
    const uint8_t two = 2;
    EXPECT(set_bool(c, &flag, 1, &two, 1) == ERROR, "a Boolean byte of 2");
    EXPECT(set_state(c, s1) == OK, "restore");
    EXPECT(get_f64(c, out, 2, v, 1) == ERROR, "nValues 1 for 2 value references");
    EXPECT(set_state(c, s1) == OK, "restore");
    EXPECT(set_time(c, 1.0) == ERROR && enter_event_mode(c) == ERROR, "functions not provided");
    EXPECT(set_state(c, s1) == OK, "restore");
    const fmi3ValueReference max_steps = MAX_STEPS_VR;
    const int32_t three = 3;
    EXPECT(set_i32(c, &max_steps, 1, &three, 1) == OK, "solver.max_steps = 3");
    EXPECT(do_step(c, t, 1e6, true, &ev, &term, &early, &last) == DISCARD, "a step of 1e6 s discarded");
    EXPECT(get_f64(c, out, 1, v, 1) == OK && v[0] == t, "and undone");
    EXPECT(terminate(c) == OK, "terminate");
    EXPECT(reset(c) == OK, "reset");
    free_instance(c);
    free_instance(c);                                  /* freed: a no-op */
    free_instance((fmi3Instance)(uintptr_t)0x12345678); /* junk: a no-op */
    EXPECT(terminate(c) == ERROR, "a freed instance refused");
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: host_fmi3 LIBRARY TOKEN [RUNS]\n"); return 2; }
    int runs = argc > 3 ? atoi(argv[3]) : 1;
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "dlopen: %s\n", dlerror()); return 2; }
    for (int r = 0; r < runs; r++) life_cycle(argv[2]);
    dlclose(lib);
    if (errors_logged == 0) { fprintf(stderr, "FAIL: no refusal was logged\n"); failures++; }
    fprintf(stderr, "host_fmi3: %d run(s), %d refusal(s) logged, %d failure(s)\n", runs, errors_logged, failures);
    return failures ? 1 : 0;
}
