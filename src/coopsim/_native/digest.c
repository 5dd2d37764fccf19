/* A 64-bit digest of a buffer's bytes: the compiled twin of
 * coopsim.interference.stream.digest_numpy (the same value).
 *
 * What it is: the bytes as native 64-bit words w_1 .. w_m (the last one padded with
 * zero bytes), each mixed with its place, summed modulo 2^64, and the sum mixed once
 * more with the byte count:
 *     digest = mix(sum_i step(w_i ^ (i * K + seed)) ^ nbytes)
 * where step(x) = y ^ (y >> 29) with y = (x ^ (x >> 32)) * M (an odd M; the first shift
 * carries the high bits down before the product carries them up) and mix is splitmix64's
 * finaliser: both bijections of 64-bit words. Any change of a
 * single word changes the sum (step is one-to-one), a change of two or more is missed
 * with a chance of about 2^-64, and a word moved to another place is mixed with another
 * key. It is a check that two buffers hold the same bytes (the interference stream's
 * inputs against the plan's), not a cryptographic hash. A sum modulo 2^64 is exact in
 * any order, so the loop may run its words in any order (the compiler's vector lanes)
 * and still give the numpy twin's value.
 *
 * About twice the speed of zlib's CRC-32 here (10 against 4.7 GB/s, one thread), which
 * it replaces there; built for AVX-512 and AVX2 as well (COOPSIM_KERNEL), the words in
 * vector lanes: 17 GB/s with AVX-512.
 */
#include <stdint.h>
#include <string.h>

#include "simd_math.h"

#define K_PLACE 0x9e3779b97f4a7c15ULL
#define M_STEP 0xff51afd7ed558ccdULL

/* one word's term: shifts and an odd multiplier, one-to-one */
static inline uint64_t step64(uint64_t x)
{
    x ^= x >> 32;
    x *= M_STEP;
    return x ^ (x >> 29);
}

static inline uint64_t mix64(uint64_t z)
{
    z ^= z >> 30;
    z *= 0xbf58476d1ce4e5b9ULL;
    z ^= z >> 27;
    z *= 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return z;
}

/* the digest of data[0 .. nbytes), keyed by seed (a previous digest, to chain buffers) */
COOPSIM_KERNEL uint64_t coopsim_digest(int64_t nbytes, const void *data, uint64_t seed)
{
    if (nbytes < 0) nbytes = 0;
    const unsigned char *p = (const unsigned char *)data;
    const int64_t m = nbytes / 8;
    uint64_t sum = 0;
    for (int64_t i = 0; i < m; ++i) {
        uint64_t w;
        memcpy(&w, p + 8 * i, 8);
        sum += step64(w ^ ((uint64_t)(i + 1) * K_PLACE + seed));
    }
    const int64_t tail = nbytes - 8 * m;
    if (tail) {
        uint64_t w = 0;
        memcpy(&w, p + 8 * m, (size_t)tail);
        sum += step64(w ^ ((uint64_t)(m + 1) * K_PLACE + seed));
    }
    return mix64(sum ^ (uint64_t)nbytes);
}
