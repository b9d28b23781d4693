/* LD_PRELOAD shim: counts the calls of MKL's Vector Mathematics functions that libtorch_cpu.so exports (torch's
 * exp, log, sqrt, sin, ... of float tensors go there) and forwards each to the real one. At exit it appends one line
 * "name calls" per function called to the file named by $VML_CALLS_OUT. tests/test_fingerprint.py uses it to check
 * that a run never reaches VML, whose results depend on the CPU. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*vml_function)(int n, const void *a, void *r, long long mode);

static vml_function resolve(const char *name) {
    void *torch = dlopen("libtorch_cpu.so", RTLD_NOW | RTLD_NOLOAD);
    vml_function real = torch ? (vml_function)dlsym(torch, name) : NULL;
    if (!real) { fprintf(stderr, "vml_calls: cannot resolve %s\n", name); abort(); }
    return real;
}

#define FUNCTIONS(X) X(vmsExp) X(vmdExp) X(vmsLn) X(vmdLn) X(vmsSqrt) X(vmdSqrt) X(vmsLog10) X(vmdLog10) \
    X(vmsLog2) X(vmdLog2) X(vmsSin) X(vmdSin) X(vmsCos) X(vmdCos) X(vmsTan) X(vmdTan) X(vmsTanh) X(vmdTanh) \
    X(vmsAcos) X(vmdAcos) X(vmsAsin) X(vmdAsin) X(vmsAtan) X(vmdAtan) X(vmsErf) X(vmdErf) X(vmsErfc) X(vmdErfc) \
    X(vmsErfInv) X(vmdErfInv) X(vmsTrunc) X(vmdTrunc)

#define WRAP(name) \
    static long long calls_##name; \
    void name(int n, const void *a, void *r, long long mode) { \
        static vml_function real; \
        if (!real) real = resolve(#name); \
        __atomic_add_fetch(&calls_##name, 1, __ATOMIC_RELAXED); \
        real(n, a, r, mode); \
    }
FUNCTIONS(WRAP)

#define REPORT(name) if (calls_##name) fprintf(out, #name " %lld\n", calls_##name);
__attribute__((destructor)) static void report(void) {
    const char *path = getenv("VML_CALLS_OUT");
    FILE *out = path ? fopen(path, "a") : NULL;
    if (!out) return;
    FUNCTIONS(REPORT)
    fclose(out);
}
