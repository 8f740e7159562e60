/* A plain FMI 2.0 co-simulation master for a system of FMUs in one process, as an OEM tool holds a supplier's
 * subsystem FMUs side by side: it loads every member's library the way its platform does (dlopen or LoadLibrary,
 * so each library is known by its file name, which is its modelIdentifier), instantiates each, and per
 * communication point exchanges the connected values (output -> input, a given number of sweeps), reads the
 * system's outputs and steps every member. Built for Linux with gcc and for Windows with MinGW-w64 (run under
 * wine), so the two platforms' libraries run the same system.
 *
 *   system_master PLAN
 *
 * The plan is a text file, one directive per line:
 *   member NAME LIBRARY RESOURCE_URI GUID VR_INITIAL_SPEED
 *   link FROM_MEMBER FROM_VR TO_MEMBER TO_VR      (connections, exchanged in this order)
 *   input MEMBER VR VALUE                          (a system input held at VALUE)
 *   steer MEMBER VR                                (a system input given the steering-wheel step below)
 *   output MEMBER VR                               (printed at each sample)
 *   run STEP N_STEPS INITIAL_SPEED SWEEPS
 * The steering-wheel step: 0.63 rad from t = 0.5 s over 0.15 s (linear ramp). Output: a line per sample, the
 * time and the outputs, at 17 significant digits. Types and library loading: fmi2_master.h. */
#include <string.h>

#include "fmi2_master.h"

typedef struct {
  char name[64];
  fmi2Component c;
  fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
  fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
  fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
  fmi2Status (*setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
  fmi2Status (*enter)(fmi2Component);
  fmi2Status (*leave)(fmi2Component);
  fmi2Status (*terminate)(fmi2Component);
  void (*free_instance)(fmi2Component);
  fmi2ValueReference speed;
} Member;

typedef struct {
  int from, to;
  fmi2ValueReference from_vr, to_vr;
} Link;

typedef struct {
  int member;
  fmi2ValueReference vr;
  double value;
  int steer;
} Port;

#define MAX 512
static Member members[32];
static Link links[MAX];
static Port inputs[64], outputs[64];
static int n_members, n_links, n_inputs, n_outputs;

static void check(fmi2Status s, const char *what, const char *member) {
  if (s != fmi2OK) {
    fprintf(stderr, "system_master: %s of %s returned status %d\n", what, member, (int)s);
    exit(3);
  }
}

static int member_index(const char *name) {
  for (int i = 0; i < n_members; i++)
    if (strcmp(members[i].name, name) == 0) return i;
  fprintf(stderr, "system_master: no member %s\n", name);
  exit(1);
}

static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void add_member(const char *name, const char *library, const char *uri, const char *guid, fmi2ValueReference speed) {
  void *lib = LOAD(library);
  if (!lib) {
    fprintf(stderr, "system_master: cannot load %s\n", library);
    exit(2);
  }
  Member *m = &members[n_members++];
  snprintf(m->name, sizeof m->name, "%s", name);
  fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean) =
      sym(lib, "fmi2Instantiate");
  m->set_real = sym(lib, "fmi2SetReal");
  m->get_real = sym(lib, "fmi2GetReal");
  m->do_step = sym(lib, "fmi2DoStep");
  m->setup = sym(lib, "fmi2SetupExperiment");
  m->enter = sym(lib, "fmi2EnterInitializationMode");
  m->leave = sym(lib, "fmi2ExitInitializationMode");
  m->terminate = sym(lib, "fmi2Terminate");
  m->free_instance = sym(lib, "fmi2FreeInstance");
  m->speed = speed;
  m->c = instantiate(name, fmi2CoSimulation, guid, uri, &callbacks, 0, 0);
  if (!m->c) {
    fprintf(stderr, "system_master: fmi2Instantiate of %s failed\n", name);
    exit(3);
  }
}

static void exchange(int sweeps) {
  for (int s = 0; s < sweeps; s++)
    for (int k = 0; k < n_links; k++) {
      Link *l = &links[k];
      fmi2Real v;
      check(members[l->from].get_real(members[l->from].c, &l->from_vr, 1, &v), "fmi2GetReal", members[l->from].name);
      check(members[l->to].set_real(members[l->to].c, &l->to_vr, 1, &v), "fmi2SetReal", members[l->to].name);
    }
}

static void set_system_inputs(double t) {
  double ramp = (t - 0.5) / 0.15;
  for (int k = 0; k < n_inputs; k++) {
    Port *p = &inputs[k];
    fmi2Real v = p->steer ? 0.63 * (ramp < 0 ? 0 : ramp > 1 ? 1 : ramp) : p->value;
    check(members[p->member].set_real(members[p->member].c, &p->vr, 1, &v), "fmi2SetReal(system input)", members[p->member].name);
  }
}

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: system_master PLAN\n");
    return 1;
  }
  FILE *plan = fopen(argv[1], "r");
  if (!plan) {
    fprintf(stderr, "system_master: cannot open %s\n", argv[1]);
    return 1;
  }
  char line[4096], a[512], b[512], c[2048], d[512];
  double h = 0, v0 = 0;
  int n = 0, sweeps = 1;
  while (fgets(line, sizeof line, plan)) {
    unsigned long x, y;
    double value;
    if (sscanf(line, "member %511s %511s %2047s %511s %lu", a, b, c, d, &x) == 5) {
      add_member(a, b, c, d, (fmi2ValueReference)x);
    } else if (sscanf(line, "link %511s %lu %511s %lu", a, &x, b, &y) == 4 && n_links < MAX) {
      links[n_links++] = (Link){member_index(a), member_index(b), (fmi2ValueReference)x, (fmi2ValueReference)y};
    } else if (sscanf(line, "input %511s %lu %lf", a, &x, &value) == 3) {
      inputs[n_inputs++] = (Port){member_index(a), (fmi2ValueReference)x, value, 0};
    } else if (sscanf(line, "steer %511s %lu", a, &x) == 2) {
      inputs[n_inputs++] = (Port){member_index(a), (fmi2ValueReference)x, 0.0, 1};
    } else if (sscanf(line, "output %511s %lu", a, &x) == 2) {
      outputs[n_outputs++] = (Port){member_index(a), (fmi2ValueReference)x, 0.0, 0};
    } else if (sscanf(line, "run %lf %d %lf %d", &h, &n, &v0, &sweeps) == 4) {
    } else if (line[0] != '\n' && line[0] != '#') {
      fprintf(stderr, "system_master: cannot read the plan line: %s", line);
      return 1;
    }
  }
  fclose(plan);
  for (int i = 0; i < n_members; i++) {
    Member *m = &members[i];
    check(m->set_real(m->c, &m->speed, 1, &v0), "fmi2SetReal(initial speed)", m->name);
    check(m->setup(m->c, 0, 0.0, 0.0, 1, n * h), "fmi2SetupExperiment", m->name);
    check(m->enter(m->c), "fmi2EnterInitializationMode", m->name);
  }
  /* In Initialization Mode the members compute their outputs from the inputs set so far: exchange until the
   * connected values agree, then start. */
  set_system_inputs(0.0);
  exchange(4 * sweeps);
  for (int i = 0; i < n_members; i++) check(members[i].leave(members[i].c), "fmi2ExitInitializationMode", members[i].name);
  for (int k = 0; k <= n; k++) {
    double t = k * h;
    set_system_inputs(t);
    exchange(sweeps);
    printf("%.17g", t);
    for (int j = 0; j < n_outputs; j++) {
      fmi2Real v;
      Port *p = &outputs[j];
      check(members[p->member].get_real(members[p->member].c, &p->vr, 1, &v), "fmi2GetReal(output)", members[p->member].name);
      printf(",%.17g", v);
    }
    printf("\n");
    if (k < n)
      for (int i = 0; i < n_members; i++) check(members[i].do_step(members[i].c, t, h, 1), "fmi2DoStep", members[i].name);
  }
  for (int i = 0; i < n_members; i++) {
    check(members[i].terminate(members[i].c), "fmi2Terminate", members[i].name);
    members[i].free_instance(members[i].c);
  }
  return 0;
}
