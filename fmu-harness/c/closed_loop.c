/* A closed loop of the three tank-impedance FMUs, written as a C importer
 * writes one: the standard's fmi2Functions.h types, dlopen (LoadLibrary on
 * Windows), a variadic logger, the allocation callbacks. It couples
 * ImpedanceScenario, TankImpedanceController and ImpedancePlant for `steps`
 * steps of 1 ms and prints, at every communication point, the bits of every
 * output of the three FMUs (one line per step, hexadecimal), so that runs of
 * the other platforms' binaries (under Wine and qemu) can be compared with
 * the linux64 run bit for bit.
 *
 * The configuration comes from a file the test writes, one `key value` per
 * line (paths, GUIDs, value references), so that this program needs no XML
 * parser: fmu-harness/src/platform.rs reads the XML and writes it.
 */
#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <inttypes.h>
#include "fmi2Functions.h"

#define MAX 64

typedef struct {
    void *lib;
    fmi2Component c;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2SetupExperimentTYPE *setup;
    fmi2EnterInitializationModeTYPE *enter;
    fmi2ExitInitializationModeTYPE *exit_init;
    fmi2SetRealTYPE *set_real;
    fmi2GetRealTYPE *get_real;
    fmi2SetIntegerTYPE *set_integer;
    fmi2DoStepTYPE *do_step;
} Fmu;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s] %s %d: ", name, category, (int)status);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

#ifdef _WIN32
static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void *find_symbol(void *lib, const char *name) { return (void *)GetProcAddress((HMODULE)lib, name); }
static const char *library_error(void) { return "LoadLibraryA failed"; }
#else
static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *find_symbol(void *lib, const char *name) { return dlsym(lib, name); }
static const char *library_error(void) { return dlerror(); }
#endif

static void *sym(void *lib, const char *name) {
    void *p = find_symbol(lib, name);
    if (!p) {
        fprintf(stderr, "missing %s\n", name);
        exit(3);
    }
    return p;
}

static Fmu load(const char *path, const char *guid, const char *name) {
    Fmu f;
    f.lib = open_library(path);
    if (!f.lib) {
        fprintf(stderr, "loading %s: %s\n", path, library_error());
        exit(2);
    }
    f.instantiate = (fmi2InstantiateTYPE *)sym(f.lib, "fmi2Instantiate");
    f.free_instance = (fmi2FreeInstanceTYPE *)sym(f.lib, "fmi2FreeInstance");
    f.setup = (fmi2SetupExperimentTYPE *)sym(f.lib, "fmi2SetupExperiment");
    f.enter = (fmi2EnterInitializationModeTYPE *)sym(f.lib, "fmi2EnterInitializationMode");
    f.exit_init = (fmi2ExitInitializationModeTYPE *)sym(f.lib, "fmi2ExitInitializationMode");
    f.set_real = (fmi2SetRealTYPE *)sym(f.lib, "fmi2SetReal");
    f.get_real = (fmi2GetRealTYPE *)sym(f.lib, "fmi2GetReal");
    f.set_integer = (fmi2SetIntegerTYPE *)sym(f.lib, "fmi2SetInteger");
    f.do_step = (fmi2DoStepTYPE *)sym(f.lib, "fmi2DoStep");
    static fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    f.c = f.instantiate(name, fmi2CoSimulation, guid, "", &cb, fmi2False, fmi2False);
    if (!f.c) {
        fprintf(stderr, "fmi2Instantiate %s failed\n", name);
        exit(4);
    }
    return f;
}

#define CHECK(call)                                                            \
    do {                                                                       \
        fmi2Status s_ = (call);                                                \
        if (s_ != fmi2OK) {                                                    \
            fprintf(stderr, "%s returned %d at step %d\n", #call, (int)s_, k); \
            return 5;                                                          \
        }                                                                      \
    } while (0)

/* `key v1 v2 ...` lines; value references as unsigned integers */
static char cfg_key[MAX][64], cfg_val[MAX][1024];
static int cfg_n;

static const char *get(const char *key) {
    for (int i = 0; i < cfg_n; i++)
        if (strcmp(cfg_key[i], key) == 0) return cfg_val[i];
    fprintf(stderr, "config has no %s\n", key);
    exit(6);
}

static int vrs(const char *key, fmi2ValueReference *out) {
    int n = 0;
    const char *p = get(key);
    char *end;
    for (;;) {
        unsigned long v = strtoul(p, &end, 10);
        if (end == p) break;
        out[n++] = (fmi2ValueReference)v;
        p = end;
    }
    return n;
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: closed_loop CONFIG\n");
        return 1;
    }
    FILE *f = fopen(argv[1], "r");
    if (!f) return 1;
    char line[1200];
    while (fgets(line, sizeof line, f) && cfg_n < MAX) {
        line[strcspn(line, "\r\n")] = 0;
        char *space = strchr(line, ' ');
        if (!space) continue;
        *space = 0;
        if (strlen(line) >= sizeof cfg_key[0] || strlen(space + 1) >= sizeof cfg_val[0]) {
            fprintf(stderr, "config line too long: %s\n", line);
            return 1;
        }
        memcpy(cfg_key[cfg_n], line, strlen(line) + 1);
        memcpy(cfg_val[cfg_n], space + 1, strlen(space + 1) + 1);
        cfg_n++;
    }
    fclose(f);
    int k = 0;
    int steps = atoi(get("steps"));
    Fmu sc = load(get("scenario.so"), get("scenario.guid"), "scenario");
    Fmu ct = load(get("controller.so"), get("controller.guid"), "controller");
    Fmu pl = load(get("plant.so"), get("plant.guid"), "plant");
    Fmu *all[3] = {&sc, &ct, &pl};
    for (int i = 0; i < 3; i++) {
        CHECK(all[i]->setup(all[i]->c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        CHECK(all[i]->enter(all[i]->c));
    }
    /* a small tank, so that the valve works */
    fmi2ValueReference p_vr[MAX];
    int np = vrs("controller.params", p_vr);
    fmi2Real p_val[MAX];
    const char *pv = get("controller.values");
    for (int i = 0; i < np; i++) p_val[i] = strtod(pv, (char **)&pv);
    CHECK(ct.set_real(ct.c, p_vr, np, p_val));
    for (int i = 0; i < 3; i++) CHECK(all[i]->exit_init(all[i]->c));

    fmi2ValueReference s_out[MAX], c_in[MAX], p_out[MAX], p_in[MAX], c_out[MAX];
    fmi2ValueReference s_all[MAX], c_all[MAX], p_all[MAX];
    int ns = vrs("scenario.out", s_out), nci = vrs("controller.in", c_in), npo = vrs("plant.out", p_out);
    int npi = vrs("plant.in", p_in), nco = vrs("controller.out", c_out);
    int nsa = vrs("scenario.all", s_all), nca = vrs("controller.all", c_all), npa = vrs("plant.all", p_all);
    fmi2Real buf[MAX], out[MAX], fin[2], all_out[3 * MAX];
    double t = 0.0;
    for (k = 0; k < steps; k++) {
        CHECK(sc.get_real(sc.c, s_out, ns, buf));          /* x_d v_d a_d Lambda_v D_v K_v F_ext */
        CHECK(pl.get_real(pl.c, p_out, npo, buf + ns));    /* x v */
        CHECK(ct.set_real(ct.c, c_in, nci, buf));
        CHECK(ct.get_real(ct.c, c_out, nco, out));         /* F_tau first */
        fin[0] = out[0];
        fin[1] = buf[ns - 1];
        CHECK(pl.set_real(pl.c, p_in, npi, fin));
        /* every output: the controller's, the scenario's, the plant's */
        CHECK(ct.get_real(ct.c, c_all, nca, all_out));
        CHECK(sc.get_real(sc.c, s_all, nsa, all_out + nca));
        CHECK(pl.get_real(pl.c, p_all, npa, all_out + nca + nsa));
        int n = nca + nsa + npa;
        for (int j = 0; j < n; j++) {
            uint64_t bits;
            memcpy(&bits, &all_out[j], sizeof bits);
            printf("%016" PRIx64 "%c", bits, j + 1 < n ? ' ' : '\n');
        }
        for (int i = 0; i < 3; i++) CHECK(all[i]->do_step(all[i]->c, t, 1e-3, fmi2True));
        t += 1e-3;
    }
    for (int i = 0; i < 3; i++) all[i]->free_instance(all[i]->c);
    return 0;
}
