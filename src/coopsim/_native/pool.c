/* A wait that keeps its core: the block pool's workers (coopsim.spatial._blocks) and its
 * callers wait here, with the GIL released (a ctypes call), for a word that another
 * thread changes, instead of sleeping in the kernel at once.
 *
 * Why: on a virtual machine a core left idle is halted, and waking the thread that slept
 * on it takes the hypervisor from 0.1 to more than 1 ms (measured on a 2-vCPU machine:
 * a block of 0.4 ms on the second thread came back 1.4 ms late when that thread had
 * slept for 15 ms). A pipeline hands its second core a block every few milliseconds, so
 * each block would wait for that wake. A worker that waits here for a few milliseconds
 * after its last block takes the next one within a microsecond; after that time it
 * sleeps (a condition variable, in Python), as a thread pool does. The same idea as the
 * spin phase of OpenMP runtimes (OMP_WAIT_POLICY, GOMP_SPINCOUNT).
 */
#define _POSIX_C_SOURCE 199309L        /* clock_gettime under -std=c11 */
#include <stdint.h>
#include <time.h>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define CPU_RELAX() _mm_pause()
#elif defined(__aarch64__) || (defined(__arm__) && defined(__ARM_ARCH) && __ARM_ARCH >= 7)
#define CPU_RELAX() __asm__ __volatile__("yield" ::: "memory")
#elif defined(__powerpc__) || defined(__powerpc64__)
#define CPU_RELAX() __asm__ __volatile__("or 27,27,27" ::: "memory")
#else
#define CPU_RELAX() ((void)0)
#endif

static int64_t now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (int64_t)t.tv_sec * 1000000000LL + t.tv_nsec;
}

/* Wait while *word == seen, at most max_ns nanoseconds; returns the word's value then
 * (seen: the time ran out). The word is read with acquire order, so what the writer
 * stored before changing it is seen after this returns. */
int64_t coopsim_spin_while(const int64_t *word, int64_t seen, int64_t max_ns)
{
    int64_t v = __atomic_load_n(word, __ATOMIC_ACQUIRE);
    if (v != seen || max_ns <= 0) return v;
    const int64_t t0 = now_ns();
    const int64_t end = max_ns > INT64_MAX - t0 ? INT64_MAX : t0 + max_ns;
    for (;;) {
        for (int i = 0; i < 128; ++i) {
            CPU_RELAX();
            v = __atomic_load_n(word, __ATOMIC_ACQUIRE);
            if (v != seen) return v;
        }
        if (now_ns() >= end) return seen;
    }
}
