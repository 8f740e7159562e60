/* What both test masters share (tests/fmu/master.c, tests/fmu/system_master.c): loading a library the way the
 * platform does (dlopen or LoadLibrary), the FMI 2.0 types as the standard's headers define them
 * (fmi2TypesPlatform.h, fmi2FunctionTypes.h), a logger that prints every message, and symbol lookup. */
#ifndef FMI2_MASTER_H
#define FMI2_MASTER_H
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#ifdef _WIN32
#include <windows.h>
#define LOAD(p) ((void *)LoadLibraryA(p))
#define SYM(h, n) ((void *)GetProcAddress((HMODULE)(h), n))
#else
#include <dlfcn.h>
#define LOAD(p) dlopen(p, RTLD_NOW | RTLD_LOCAL)
#define SYM(h, n) dlsym(h, n)
#endif

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
  void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
  void *(*allocateMemory)(size_t, size_t);
  void (*freeMemory)(void *);
  void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
  fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category, fmi2String message, ...) {
  va_list args;
  (void)env;
  va_start(args, message);
  fprintf(stderr, "[%s %d %s] ", name, (int)status, category);
  vfprintf(stderr, message, args);
  fprintf(stderr, "\n");
  va_end(args);
}

static void *sym(void *lib, const char *name) {
  void *f = SYM(lib, name);
  if (!f) {
    fprintf(stderr, "the library has no %s\n", name);
    exit(2);
  }
  return f;
}

#endif
