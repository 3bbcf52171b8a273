// LD_PRELOAD shim for benchmarks/copies.sh: counts the calls to memcpy and
// memmove and the bytes they move, and prints both at exit.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned long long calls, bytes;
// with COPIES_SIZES set: how many copies of each size (up to 64 KiB)
#define SIZES 65536
static unsigned long long by_size[SIZES];
static void *(*real_memcpy)(void *, const void *, size_t);
static void *(*real_memmove)(void *, const void *, size_t);

static void report(void) {
  fprintf(stderr, "memcpy+memmove: %llu calls, %llu bytes\n", calls, bytes);
  if (getenv("COPIES_SIZES"))
    for (int n = 0; n < SIZES; ++n)
      if (by_size[n]) fprintf(stderr, "size %d: %llu\n", n, by_size[n]);
}

__attribute__((constructor)) static void init(void) {
  real_memcpy = dlsym(RTLD_NEXT, "memcpy");
  real_memmove = dlsym(RTLD_NEXT, "memmove");
  atexit(report);
}

void *memcpy(void *d, const void *s, size_t n) {
  calls++;
  bytes += n;
  if (n < SIZES) by_size[n]++;
  if (!real_memcpy) {  // before the constructor ran: copy by hand
    char *dc = d;
    const char *sc = s;
    while (n--) *dc++ = *sc++;
    return d;
  }
  return real_memcpy(d, s, n);
}

void *memmove(void *d, const void *s, size_t n) {
  calls++;
  bytes += n;
  if (n < SIZES) by_size[n]++;
  if (!real_memmove) {
    char *dc = d;
    const char *sc = s;
    if (dc < sc)
      while (n--) *dc++ = *sc++;
    else
      while (n--) dc[n] = sc[n];
    return d;
  }
  return real_memmove(d, s, n);
}
