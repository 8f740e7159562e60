/* A plain FMI 2.0 co-simulation master, as an OEM tool would drive the FMU: it loads the library the way its
 * platform does (dlopen or LoadLibrary), follows the standard's call sequence (fmi2Instantiate, SetupExperiment,
 * Enter/ExitInitializationMode, SetReal/GetReal/DoStep per communication step, Terminate, FreeInstance), and
 * prints every sample's outputs. Built for Linux with gcc and for Windows with MinGW-w64 (run under wine), so the
 * two platforms' libraries run the same step steer.
 *
 *   master LIBRARY RESOURCE_URI GUID STEP N_STEPS VR_SPEED VR_SW VR_DRIVE VR_OUT...
 *
 * Inputs: initial speed 22.2222 m/s, a steering-wheel step of 0.63 rad from t = 0.5 s over 0.15 s (linear ramp),
 * drive torque 160 N m. Output: a line per sample, the time and the outputs, at 17 significant digits.
 * Types and library loading: fmi2_master.h. */
#include "fmi2_master.h"

static void check(fmi2Status s, const char *what) {
  if (s != fmi2OK) {
    fprintf(stderr, "master: %s returned status %d\n", what, (int)s);
    exit(3);
  }
}

int main(int argc, char **argv) {
  if (argc < 10) {
    fprintf(stderr, "usage: master LIBRARY RESOURCE_URI GUID STEP N_STEPS VR_SPEED VR_SW VR_DRIVE VR_OUT...\n");
    return 1;
  }
  void *lib = LOAD(argv[1]);
  if (!lib) {
    fprintf(stderr, "master: cannot load %s\n", argv[1]);
    return 2;
  }
  fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean) =
      sym(lib, "fmi2Instantiate");
  fmi2Status (*setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) = sym(lib, "fmi2SetupExperiment");
  fmi2Status (*enter)(fmi2Component) = sym(lib, "fmi2EnterInitializationMode");
  fmi2Status (*leave)(fmi2Component) = sym(lib, "fmi2ExitInitializationMode");
  fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *) = sym(lib, "fmi2SetReal");
  fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *) = sym(lib, "fmi2GetReal");
  fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) = sym(lib, "fmi2DoStep");
  fmi2Status (*terminate)(fmi2Component) = sym(lib, "fmi2Terminate");
  void (*free_instance)(fmi2Component) = sym(lib, "fmi2FreeInstance");

  double h = atof(argv[4]);
  int n = atoi(argv[5]);
  fmi2ValueReference speed = (fmi2ValueReference)atol(argv[6]), inputs[2] = {(fmi2ValueReference)atol(argv[7]), (fmi2ValueReference)atol(argv[8])};
  size_t n_out = (size_t)(argc - 9);
  fmi2ValueReference *outs = malloc(n_out * sizeof *outs);
  fmi2Real *values = malloc(n_out * sizeof *values);
  for (size_t j = 0; j < n_out; j++) outs[j] = (fmi2ValueReference)atol(argv[9 + j]);

  fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
  fmi2Component c = instantiate("master", fmi2CoSimulation, argv[3], argv[2], &cb, 0, 0);
  if (!c) {
    fprintf(stderr, "master: fmi2Instantiate failed\n");
    return 3;
  }
  fmi2Real v0 = 22.2222;
  check(set_real(c, &speed, 1, &v0), "fmi2SetReal(initial speed)");
  check(setup(c, 0, 0.0, 0.0, 1, n * h), "fmi2SetupExperiment");
  check(enter(c), "fmi2EnterInitializationMode");
  /* The inputs at the start time are set in Initialization Mode: the FMU starts in equilibrium with them. */
  fmi2Real u0[2] = {0.0, 160.0};
  check(set_real(c, inputs, 2, u0), "fmi2SetReal(start inputs)");
  check(leave(c), "fmi2ExitInitializationMode");
  for (int k = 0; k <= n; k++) {
    double t = k * h, ramp = (t - 0.5) / 0.15;
    fmi2Real u[2] = {0.63 * (ramp < 0 ? 0 : ramp > 1 ? 1 : ramp), 160.0};
    check(set_real(c, inputs, 2, u), "fmi2SetReal(inputs)");
    check(get_real(c, outs, n_out, values), "fmi2GetReal");
    printf("%.17g", t);
    for (size_t j = 0; j < n_out; j++) printf(",%.17g", values[j]);
    printf("\n");
    if (k < n) check(do_step(c, t, h, 1), "fmi2DoStep");
  }
  check(terminate(c), "fmi2Terminate");
  free_instance(c);
  free(outs);
  free(values);
  return 0;
}
