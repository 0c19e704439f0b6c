/* Times the packaged FMU through its C ABI, as a co-simulation master calls it, beside a dense
 * 50x50 matrix-vector product compiled here (the yardstick, measured in the same run).
 *
 *   fmu_harness LIBRARY[:BASELINE] GUID VR_INPUT VR_SOLVER VR_OUTPUT...
 *
 * Prints, per operation, the best time over many repetitions (ns) and its ratio to the product.
 * With a BASELINE library (another build of the same FMU, same GUID and value references) each
 * repetition times both in turn, and a column gives LIBRARY's time over BASELINE's. Built and
 * run by benches/fmu_harness.sh. */
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void *Component;
typedef unsigned int VR;
typedef int Status;
typedef struct {
    void (*logger)(void *, const char *, Status, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*release)(void *);
    void (*step_finished)(void *, Status);
    void *environment;
} Callbacks;

static void logger(void *env, const char *name, Status status, const char *category,
                   const char *format, ...) {
    (void)env;
    (void)category;
    va_list args;
    va_start(args, format);
    fprintf(stderr, "[%s, status %d] ", name, status);
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
}

/* The FMI 2.0 functions of one loaded library. */
typedef struct {
    Component (*instantiate)(const char *, int, const char *, const char *, const Callbacks *, int,
                             int);
    Status (*setup)(Component, int, double, double, int, double);
    Status (*enter_init)(Component);
    Status (*exit_init)(Component);
    Status (*reset)(Component);
    Status (*set_real)(Component, const VR *, size_t, const double *);
    Status (*set_integer)(Component, const VR *, size_t, const int *);
    Status (*set_input_derivatives)(Component, const VR *, size_t, const int *, const double *);
    Status (*do_step)(Component, double, double, int);
    Status (*get_real)(Component, const VR *, size_t, double *);
    void (*free_instance)(Component);
} Fmu;

/* The library being timed. */
static const Fmu *fmu;

static void *symbol(void *library, const char *name) {
    void *f = dlsym(library, name);
    if (!f) {
        fprintf(stderr, "missing %s\n", name);
        exit(2);
    }
    return f;
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void check(Status s, const char *what) {
    if (s != 0) {
        fprintf(stderr, "%s returned %d\n", what, s);
        exit(1);
    }
}

#define STEPS 500
#define H 1e-3
#define REPEATS 1000

/* The paper's ramp: 192 m/s^2 at 0.25 s (6 H / tc^3 with H = 2 m, tc = 0.25 s), then 0. */
static double ramp(double t) { return t < 0.25 ? 768.0 * t : 0.0; }

static Component start(const char *guid, VR solver_vr, int solver) {
    static Callbacks callbacks = {logger, calloc, free, NULL, NULL};
    Component c = fmu->instantiate("bench", 1, guid, NULL, &callbacks, 0, 0);
    if (!c) exit(1);
    check(fmu->setup(c, 0, 0.0, 0.0, 0, 0.0), "setup");
    check(fmu->enter_init(c), "enter");
    check(fmu->set_integer(c, &solver_vr, 1, &solver), "solver");
    check(fmu->exit_init(c), "exit");
    return c;
}

static void restart(Component c) {
    check(fmu->reset(c), "reset");
    check(fmu->setup(c, 0, 0.0, 0.0, 0, 0.0), "setup");
    check(fmu->enter_init(c), "enter");
}

/* Time per step (s) of one 0.5 s run: SetReal of the input and, when `derivatives` is set, its
 * derivative (else the input is held over each step, as an importer without input derivatives
 * does), DoStep, and GetReal of `n` outputs (none when n is 0). */
static double step_time(Component c, VR input, const VR *outputs, size_t n, VR solver_vr,
                        int solver, int derivatives) {
    static double values[512];
    const int order = 1;
    restart(c);
    check(fmu->set_integer(c, &solver_vr, 1, &solver), "solver");
    check(fmu->exit_init(c), "exit");
    double t0 = now();
    for (int k = 0; k < STEPS; k++) {
        double t = k * H, a = ramp(t), rate = (ramp(t + H) - a) / H;
        fmu->set_real(c, &input, 1, &a);
        if (derivatives) fmu->set_input_derivatives(c, &input, 1, &order, &rate);
        check(fmu->do_step(c, t, H, 1), "step");
        if (n) fmu->get_real(c, outputs, n, values);
    }
    return (now() - t0) / STEPS;
}

/* Time of GetReal of one output over one 0.5 s run, the clock's own cost included: the first
 * call after a step (which computes the outputs) when `first` is set, else a call repeated on
 * the same state. */
static double one_output_time(Component c, VR input, VR output, int first) {
    double value, total = 0;
    restart(c);
    check(fmu->exit_init(c), "exit");
    for (int k = 0; k < STEPS; k++) {
        double t = k * H, a = ramp(t);
        fmu->set_real(c, &input, 1, &a);
        check(fmu->do_step(c, t, H, 1), "step");
        if (!first) fmu->get_real(c, &output, 1, &value);
        double t0 = now();
        fmu->get_real(c, &output, 1, &value);
        total += now() - t0;
    }
    return total / STEPS;
}

/* The clock's own cost, to subtract from the single-call timings above (best from best). */
static double clock_cost(void) {
    double total = 0;
    for (int k = 0; k < STEPS; k++) {
        double t0 = now();
        total += now() - t0;
    }
    return total / STEPS;
}

/* A dense 50x50 A stored by columns, and x. */
enum { N = 50 };
static double a[N * N], x[N], y[N];

static void fill_matrix(void) {
    for (int i = 0; i < N * N; i++) a[i] = 1.0 / (1 + i % 97);
    for (int i = 0; i < N; i++) x[i] = 1e-3 * i;
}

/* The next product's x[k % N] from the last product: dependent on it, and of a bounded size (x
 * decaying by 10^-3 per product would reach subnormal numbers). */
static double next_x(int k, double y) { return 1e-3 * (1 + k % 7) + 1e-6 * y; }

/* A yardstick: y = A x as a sum of scaled columns (the form the compiler vectorises without
 * reassociating sums); time per product (s) over 2,000 products, each x taken from the last y
 * (a stepper's products depend on each other so). */
static double matvec_time(void) {
    double t0 = now();
    for (int k = 0; k < 2000; k++) {
        for (int i = 0; i < N; i++) y[i] = 0;
        for (int j = 0; j < N; j++) {
            const double xj = x[j];
            for (int i = 0; i < N; i++) y[i] += a[j * N + i] * xj;
        }
        x[k % N] = next_x(k, y[(k + 7) % N]);
    }
    return (now() - t0) / 2000;
}

static Fmu load(const char *path) {
    void *library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "%s\n", dlerror());
        exit(2);
    }
    Fmu f = {
        symbol(library, "fmi2Instantiate"),
        symbol(library, "fmi2SetupExperiment"),
        symbol(library, "fmi2EnterInitializationMode"),
        symbol(library, "fmi2ExitInitializationMode"),
        symbol(library, "fmi2Reset"),
        symbol(library, "fmi2SetReal"),
        symbol(library, "fmi2SetInteger"),
        symbol(library, "fmi2SetRealInputDerivatives"),
        symbol(library, "fmi2DoStep"),
        symbol(library, "fmi2GetReal"),
        symbol(library, "fmi2FreeInstance"),
    };
    return f;
}

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: %s LIBRARY[:BASELINE] GUID[:BASELINE_GUID] VR_INPUT VR_SOLVER VR_OUTPUT...\n",
                argv[0]);
        return 2;
    }
    /* Each build is its own library (RTLD_LOCAL): both can be loaded side by side. */
    char *baseline = strchr(argv[1], ':');
    if (baseline) *baseline++ = '\0';
    int libraries = baseline ? 2 : 1;
    Fmu fmus[2];
    fmus[0] = load(argv[1]);
    if (baseline) fmus[1] = load(baseline);

    /* The baseline's GUID differs whenever the interface text changed between the builds. */
    const char *guids[2] = {argv[2], argv[2]};
    char *baseline_guid = strchr(argv[2], ':');
    if (baseline_guid) {
        *baseline_guid++ = '\0';
        guids[1] = baseline_guid;
    }
    VR input = (VR)atoi(argv[3]), solver_vr = (VR)atoi(argv[4]);
    size_t n = (size_t)(argc - 5);
    if (n > 512) return 2;
    VR outputs[512];
    for (size_t i = 0; i < n; i++) outputs[i] = (VR)atoi(argv[5 + i]);

    fill_matrix();
    Component instances[2];
    for (int l = 0; l < libraries; l++) {
        fmu = &fmus[l];
        instances[l] = start(guids[l], solver_vr, 1);
    }
    enum { ROWS = 7, CLOCK = ROWS };
    const char *what[ROWS] = {
        "dense 50x50 matrix-vector product, plain loop (C)",
        "exact: SetReal + DoStep + GetReal of every output",
        "exact: SetReal + DoStep",
        "exact, input held (no derivatives): SetReal + DoStep",
        "newmark: SetReal + DoStep + GetReal of every output",
        "GetReal of one output, first after a step",
        "GetReal of one output, again",
    };
    /* The machine's speed drifts within seconds: every repetition times each operation (of each
     * library) once, so that the best of each comes from the same spells of the machine's
     * speed. */
    double best[2][ROWS + 1];
    for (int l = 0; l < 2; l++)
        for (int i = 0; i <= ROWS; i++) best[l][i] = 1e9;
    for (int r = 0; r < REPEATS; r++) {
        for (int l = 0; l < libraries; l++) {
            fmu = &fmus[l];
            Component c = instances[l];
            double seconds[ROWS + 1] = {
                matvec_time(),
                step_time(c, input, outputs, n, solver_vr, 1, 1),
                step_time(c, input, outputs, 0, solver_vr, 1, 1),
                step_time(c, input, outputs, 0, solver_vr, 1, 0),
                step_time(c, input, outputs, n, solver_vr, 2, 1),
                one_output_time(c, input, outputs[n - 1], 1),
                one_output_time(c, input, outputs[n - 1], 0),
                clock_cost(),
            };
            for (int i = 0; i <= ROWS; i++)
                if (seconds[i] < best[l][i]) best[l][i] = seconds[i];
        }
    }
    for (int l = 0; l < libraries; l++) {
        fmu = &fmus[l];
        fmu->free_instance(instances[l]);
        best[l][5] -= best[l][CLOCK];
        best[l][6] -= best[l][CLOCK];
    }
    printf("%-58s %10s %8s", "operation (h = 1 ms, best of 1000 runs of 0.5 s)", "ns", "ratio");
    printf(baseline ? " %10s %8s\n" : "\n", "baseline", "/ base");
    for (int i = 0; i < ROWS; i++) {
        printf("%-58s %10.1f %8.2f", what[i], best[0][i] * 1e9, best[0][i] / best[0][0]);
        if (baseline)
            printf(" %10.1f %8.2f", best[1][i] * 1e9, best[0][i] / best[1][i]);
        printf("\n");
    }
    printf("(%zu outputs; ratio: to the product of this run; C at -O3 "
           "-march=native)\n", n);
    return 0;
}
