// A library with a small thread_local block, for dtls_probe.cpp: loaded with dlopen, its block is
// dynamic TLS, which glibc 2.36 takes from malloc (32 bytes) on a thread's first access.
extern "C" {
thread_local void *zs_dtls_block[4];
void **ZsDtlsBlock() { return zs_dtls_block; }
}
