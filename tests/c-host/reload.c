/* Loads and unloads the FMU's shared library as fmpy does at every simulate_fmu: dlopen, one
 * life cycle (instantiate, set inputs and a Boolean, initialize, steps, get, terminate, free),
 * dlclose, `loops` times. tests/c_host.rs runs it under valgrind memcheck: any storage the
 * library keeps in its globals after its last instance is freed is unreachable after dlclose
 * and shows as "definitely lost" (or "possibly lost") once per loop.
 *
 * The life cycle also takes an FMU state (kept for fmi2FreeInstance to free), reads a
 * coefficient in use (`effective.*`, a lazily filled cache), switches the debug log on and has
 * one call refused (fmi2Error, then fmi2Reset), so that every registry and cache is touched.
 *
 * Usage: reload <path of the .so> <GUID> [loops]
 * Exit status: 0 when every call returned fmi2OK and the library unloaded, 1 otherwise. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

#include "fmi2_types.h"

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *fmt, ...) {
    (void)env; (void)name; (void)status; (void)category; (void)fmt;
}

static int failures = 0;
#define EXPECT_OK(call)                                                                   \
    do {                                                                                  \
        int got_ = (call);                                                                \
        if (got_ != 0) {                                                                  \
            fprintf(stderr, "reload.c:%d: %s returned %d\n", __LINE__, #call, got_);      \
            failures++;                                                                   \
        }                                                                                 \
    } while (0)

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "reload.c: %s not exported: %s\n", name, dlerror());
        exit(1);
    }
    return p;
}

static void one_load(const char *path, const char *guid) {
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "reload.c: dlopen: %s\n", dlerror());
        exit(1);
    }
    fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int) =
        sym(lib, "fmi2Instantiate");
    void (*FreeInstance)(fmi2Component) = sym(lib, "fmi2FreeInstance");
    fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double) = sym(lib, "fmi2SetupExperiment");
    fmi2Status (*EnterInit)(fmi2Component) = sym(lib, "fmi2EnterInitializationMode");
    fmi2Status (*ExitInit)(fmi2Component) = sym(lib, "fmi2ExitInitializationMode");
    fmi2Status (*Terminate)(fmi2Component) = sym(lib, "fmi2Terminate");
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *) = sym(lib, "fmi2GetReal");
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *) = sym(lib, "fmi2SetReal");
    fmi2Status (*SetBoolean)(fmi2Component, const fmi2ValueReference *, size_t, const int *) = sym(lib, "fmi2SetBoolean");
    fmi2Status (*DoStep)(fmi2Component, double, double, int) = sym(lib, "fmi2DoStep");
    fmi2Status (*Reset)(fmi2Component) = sym(lib, "fmi2Reset");
    fmi2Status (*SetDebugLogging)(fmi2Component, int, size_t, const char *const *) = sym(lib, "fmi2SetDebugLogging");
    fmi2Status (*GetFMUstate)(fmi2Component, void **) = sym(lib, "fmi2GetFMUstate");

    static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    static const fmi2ValueReference alpha_vr[2] = {ALPHA1_VR, ALPHA2_VR};
    static const fmi2ValueReference out_vr = OUTPUT_VR, bool_vr = BOOL_VR, effective_vr = EFFECTIVE_VR;
    const double alpha[2] = {0.4, 0.3};
    const int on = 1;
    double y = 0.0, t = 0.0;
    fmi2Component c = Instantiate("reload", 1, guid, NULL, &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "reload.c: fmi2Instantiate failed\n");
        exit(1);
    }
    EXPECT_OK(SetDebugLogging(c, 1, 0, NULL));
    const double nan = 0.0 / 0.0;
    if (SetReal(c, alpha_vr, 1, &nan) != 3) {
        fprintf(stderr, "reload.c: a NaN was not refused\n");
        failures++;
    }
    EXPECT_OK(Reset(c));
    EXPECT_OK(SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0));
    EXPECT_OK(SetReal(c, alpha_vr, 2, alpha));
    EXPECT_OK(SetBoolean(c, &bool_vr, 1, &on));
    EXPECT_OK(EnterInit(c));
    EXPECT_OK(ExitInit(c));
    for (int k = 0; k < 5; k++, t += 0.1)
        EXPECT_OK(DoStep(c, t, 0.1, 1));
    EXPECT_OK(GetReal(c, &out_vr, 1, &y));
    EXPECT_OK(GetReal(c, &effective_vr, 1, &y));
    void *state = NULL;
    EXPECT_OK(GetFMUstate(c, &state));
    EXPECT_OK(Terminate(c));
    FreeInstance(c);
    if (dlclose(lib) != 0) {
        fprintf(stderr, "reload.c: dlclose: %s\n", dlerror());
        failures++;
    }
    /* Unloaded for real? (glibc keeps a library that registered thread-local destructors.) */
    void *still = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
    if (still) {
        fprintf(stderr, "reload.c: the library stayed loaded after dlclose\n");
        dlclose(still);
        failures++;
    }
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s <library.so> <GUID> [loops]\n", argv[0]);
        return 2;
    }
    int loops = argc > 3 ? atoi(argv[3]) : 5;
    for (int k = 0; k < loops; k++)
        one_load(argv[1], argv[2]);
    printf("reload: %d loads and unloads, %d failures\n", loops, failures);
    return failures ? 1 : 0;
}
