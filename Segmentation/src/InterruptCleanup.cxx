#include "InterruptCleanup.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <initializer_list>
#include <sys/syscall.h>
#include <unistd.h>

namespace tagmesh::detail {
namespace {

constexpr int kSlots = 64;
constexpr int kPath = 4096;

struct Slot {
  std::atomic<int> kind{0}; // 0 free, else PendingKind
  char path[kPath];
};
Slot slots[kSlots];

struct Dirent64 {
  unsigned long long ino;
  long long off;
  unsigned short reclen;
  unsigned char type;
  char name[1];
};

// Removes `path` and everything below it with system calls only (no allocation).
void removeTree(const char* path, int depth)
{
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    ::unlink(path);
    return;
  }
  char buf[4096];
  char child[kPath];
  const std::size_t len = std::strlen(path);
  for (int pass = 0; pass < 8; ++pass) {
    ::lseek(fd, 0, SEEK_SET);
    bool removed = false;
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0)
        break;
      for (long at = 0; at < n;) {
        const auto* d = reinterpret_cast<const Dirent64*>(buf + at);
        at += d->reclen;
        if (!std::strcmp(d->name, ".") || !std::strcmp(d->name, ".."))
          continue;
        if (::unlinkat(fd, d->name, 0) == 0) {
          removed = true;
          continue;
        }
        const std::size_t nl = std::strlen(d->name);
        if (depth < 16 && len + 1 + nl < kPath) { // a folder: empty it first
          std::memcpy(child, path, len);
          child[len] = '/';
          std::memcpy(child + len + 1, d->name, nl + 1);
          removeTree(child, depth + 1);
          removed = true;
        }
      }
    }
    if (!removed)
      break;
  }
  ::close(fd);
  ::rmdir(path);
}

void onSignal(int sig)
{
  for (Slot& s : slots) {
    const int k = s.kind.load();
    if (k == static_cast<int>(PendingKind::Tree))
      removeTree(s.path, 0);
    else if (k == static_cast<int>(PendingKind::File))
      ::unlink(s.path);
  }
  for (Slot& s : slots)
    if (s.kind.load() == static_cast<int>(PendingKind::EmptyFolder))
      ::rmdir(s.path); // only when nothing else is in it
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

} // namespace

int rememberPending(const char* path, PendingKind kind)
{
  if (std::strlen(path) >= static_cast<std::size_t>(kPath))
    return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (slots[i].kind.compare_exchange_strong(expected, -1)) { // reserved: the handler skips it
      std::strcpy(slots[i].path, path);
      slots[i].kind.store(static_cast<int>(kind));
      return i;
    }
  }
  return -1;
}

void forgetPending(int slot)
{
  if (slot >= 0 && slot < kSlots)
    slots[slot].kind.store(0);
}

void installInterruptHandlers()
{
  static std::atomic<bool> done{false};
  if (done.exchange(true))
    return;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sigaddset(&sa.sa_mask, SIGHUP);
  for (int s : {SIGINT, SIGTERM, SIGHUP})
    ::sigaction(s, &sa, nullptr);
}

} // namespace tagmesh::detail
