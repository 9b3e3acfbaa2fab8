/* The two limits of a roofline on one core: memory bandwidth (STREAM's triad a = b + s c over
   arrays far larger than the caches, best of several passes) and peak double-precision
   arithmetic (independent chains of fused multiply-adds in the widest vectors the compiler is
   allowed, -march=native). See README.md ("The limit").

     cc -O3 -march=native -fopenmp-simd -o machine_limits machine_limits.c && ./machine_limits
     cc -O3 -march=x86-64-v3 -fopenmp-simd -DWIDTH=4 -o machine_limits_avx2 machine_limits.c
   (the second: the AVX2/FMA peak, what the package's row functions are compiled for)         */

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double triad_bandwidth(size_t n, int passes)
{
  double *a = malloc(n * sizeof(double)), *b = malloc(n * sizeof(double)),
         *c = malloc(n * sizeof(double));
  for (size_t i = 0; i < n; i++) a[i] = 0.0, b[i] = 1.0, c[i] = 2.0;
  double best = 1e30;
  for (int p = 0; p < passes; p++) {
    const double t0 = now();
    for (size_t i = 0; i < n; i++) a[i] = b[i] + 3.0 * c[i];
    const double t = now() - t0;
    if (t < best) best = t;
  }
  volatile double sink = a[n / 2];
  (void) sink;
  free(a), free(b), free(c);
  /* three arrays move (two read, one written; the write-allocate read is not counted, as in
     STREAM) */
  return 3.0 * n * sizeof(double) / best;
}

/* WIDTH doubles per vector chain (8: AVX-512, 4: AVX2), CHAINS chains: enough independent
   FMAs to cover their latency on two units, few enough to stay in registers */
#ifndef WIDTH
#define WIDTH 8
#endif
#ifndef CHAINS
#define CHAINS 12
#endif
static double fma_peak(long iterations)
{
  double x[CHAINS][WIDTH];
  for (int c = 0; c < CHAINS; c++)
    for (int w = 0; w < WIDTH; w++) x[c][w] = 1.0 + 1e-9 * (c * WIDTH + w);
  const double m = 0.999999999, s = 1e-10;
  const double t0 = now();
  for (long it = 0; it < iterations; it++)
    for (int c = 0; c < CHAINS; c++)
#pragma omp simd
      for (int w = 0; w < WIDTH; w++) x[c][w] = x[c][w] * m + s;
  const double t = now() - t0;
  double sum = 0.0;
  for (int c = 0; c < CHAINS; c++)
    for (int w = 0; w < WIDTH; w++) sum += x[c][w];
  volatile double sink = sum;
  (void) sink;
  return 2.0 * CHAINS * WIDTH * (double) iterations / t; /* an FMA is two flops */
}

int main(void)
{
  const double bw = triad_bandwidth((size_t) 1 << 25, 10); /* 3 x 256 MB */
  const double l2 = triad_bandwidth((size_t) 1 << 14, 20000); /* 3 x 128 kB: in L2 */
  const double peak = fma_peak(100000000L);
  printf("triad bandwidth, main memory: %.1f GB/s\n", bw * 1e-9);
  printf("triad bandwidth, in L2:       %.1f GB/s\n", l2 * 1e-9);
  printf("peak double-precision FMA:    %.1f GFLOP/s\n", peak * 1e-9);
  return 0;
}
