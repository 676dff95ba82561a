/* The FMI 2.0 types the C hosts of tests/c_host.rs use (host.c, reload.c): the standard's
 * fmi2Component, fmi2FMUstate, fmi2ValueReference, fmi2Status and fmi2CallbackFunctions, written
 * out so that the hosts need no FMI headers. */
#ifndef ELECTRIC_SHIP_TEST_FMI2_TYPES_H
#define ELECTRIC_SHIP_TEST_FMI2_TYPES_H

#include <stddef.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef void (*logger_t)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    logger_t logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

#endif
