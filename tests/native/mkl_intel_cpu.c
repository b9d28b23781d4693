/* LD_PRELOAD shim: MKL (inside libtorch_cpu.so) asks these whether it runs on an Intel CPU; answering yes makes it
 * take the code branches it takes on Intel CPUs (MKL_VERBOSE then names "Intel(R) SSE2 enabled processors" under
 * MKL_CBWR=COMPATIBLE), so that an AMD machine can check that the pinned run does not depend on that choice. */
int mkl_serv_intel_cpu_true(void) { return 1; }
int mkl_serv_intel_cpu(void) { return 1; }
