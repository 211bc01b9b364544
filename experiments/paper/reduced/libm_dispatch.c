/* Does glibc's libm give the same bits with and without AVX2/FMA? A hash per function over
 * 2 million inputs; reproducibility.sh runs it plainly and with GLIBC_TUNABLES hiding the
 * features, and compares. (glibc picks FMA or SSE2 variants of several double functions at run
 * time by CPU feature.) */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

int main(void) {
  const char* names[] = {"exp", "log", "sin", "cos", "tanh", "pow", "expf", "logf", "tanhf"};
  uint64_t hash[9] = {0}, x = 88172645463325252ull;
  for (int i = 0; i < 2000000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    const double u = (double)(x >> 11) / 9007199254740992.0;
    const double v[9] = {exp(u * 20 - 10), log(u * 100 + 1e-9), sin(u * 100), cos(u * 100), tanh(u * 10 - 5),
                         pow(u * 3, 2.5 + u), expf((float)(u * 20 - 10)), logf((float)(u * 100 + 1e-9)),
                         tanhf((float)(u * 10 - 5))};
    for (int k = 0; k < 9; ++k) {
      uint64_t bits;
      memcpy(&bits, &v[k], sizeof bits);
      hash[k] = (hash[k] ^ bits) * 1099511628211ull;
    }
  }
  for (int k = 0; k < 9; ++k) printf("%s %016llx\n", names[k], (unsigned long long)hash[k]);
  return 0;
}
