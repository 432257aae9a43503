#pragma once
// Private to OutputStage.cxx: what a run has begun to write (staging folders, temporary
// files, output folders it created), so that SIGINT, SIGTERM or SIGHUP removes it before the
// process dies. The handler uses only async-signal-safe system calls.

namespace tagmesh::detail {

enum class PendingKind { Tree = 1, File = 2, EmptyFolder = 3 };

/// Registers a path; returns a slot for forget() (-1 when the table is full: not cleaned).
int rememberPending(const char* path, PendingKind kind);
void forgetPending(int slot);

/// Installs the handlers (idempotent).
void installInterruptHandlers();

} // namespace tagmesh::detail
