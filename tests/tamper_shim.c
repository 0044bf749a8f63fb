/* A man in the middle for tests, preloaded (LD_PRELOAD) into one process: every Nth UDP datagram
 * of at least M bytes that the process sends to a DDS user-data port leaves with the bytes of its
 * second half flipped (the data a sample carries, whatever its layout), and the original never
 * leaves. The process's own buffers are not touched (its
 * retransmissions go out whole). Each flip is logged, a line to a file, so a test can tell it
 * happened.
 *   VOROSWARM_TAMPER_EVERY=N      flip every Nth datagram that qualifies (unset or 0: none)
 *   VOROSWARM_TAMPER_MIN_BYTES=M  smallest datagram flipped (default 200: data, not acknowledgements)
 *   VOROSWARM_TAMPER_FROM_PORT=P  user-data ports are P, P + 2, P + 4, ... (Cyclone: 7411 + 250 domain)
 *   VOROSWARM_TAMPER_LOG=FILE     where each flip is logged */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

static ssize_t (*real_sendmsg)(int, const struct msghdr*, int);
static long every, min_bytes = 200, from_port;
static long seen;
static int log_fd = -1;

static long env_number(const char* name, long fallback) {
  const char* v = getenv(name);
  return v && *v ? strtol(v, NULL, 10) : fallback;
}

__attribute__((constructor)) static void tamper_init(void) {
  real_sendmsg = (ssize_t(*)(int, const struct msghdr*, int))dlsym(RTLD_NEXT, "sendmsg");
  every = env_number("VOROSWARM_TAMPER_EVERY", 0);
  min_bytes = env_number("VOROSWARM_TAMPER_MIN_BYTES", 200);
  from_port = env_number("VOROSWARM_TAMPER_FROM_PORT", 7411);
  const char* log = getenv("VOROSWARM_TAMPER_LOG");
  if (log && *log) log_fd = open(log, O_WRONLY | O_CREAT | O_APPEND, 0644);
}

static int user_data_port(const struct msghdr* msg) {
  if (!msg->msg_name || msg->msg_namelen < sizeof(struct sockaddr_in)) return 0;
  const struct sockaddr_in* to = (const struct sockaddr_in*)msg->msg_name;
  if (to->sin_family != AF_INET) return 0;
  const long port = ntohs(to->sin_port);
  return port >= from_port && (port - from_port) % 2 == 0;
}

ssize_t sendmsg(int fd, const struct msghdr* msg, int flags) {
  size_t bytes = 0;
  for (size_t k = 0; k < msg->msg_iovlen; ++k) bytes += msg->msg_iov[k].iov_len;
  if (every <= 0 || bytes < (size_t)min_bytes || !user_data_port(msg) || __atomic_add_fetch(&seen, 1, __ATOMIC_RELAXED) % every != 0)
    return real_sendmsg(fd, msg, flags);
  char* copy = malloc(bytes);
  if (!copy) return real_sendmsg(fd, msg, flags);
  size_t at = 0;
  for (size_t k = 0; k < msg->msg_iovlen; ++k) {
    memcpy(copy + at, msg->msg_iov[k].iov_base, msg->msg_iov[k].iov_len);
    at += msg->msg_iov[k].iov_len;
  }
  for (size_t k = bytes / 2; k < bytes; ++k) copy[k] ^= 0x5a;
  struct iovec whole = {copy, bytes};
  struct msghdr flipped = *msg;
  flipped.msg_iov = &whole;
  flipped.msg_iovlen = 1;
  const ssize_t sent = real_sendmsg(fd, &flipped, flags);
  free(copy);
  if (log_fd >= 0) {
    char line[64];
    const int n = snprintf(line, sizeof line, "flipped bytes %zu to %zu\n", bytes / 2, bytes);
    if (n > 0 && write(log_fd, line, (size_t)n) < 0) { /* the log is best effort */ }
  }
  return sent;
}
