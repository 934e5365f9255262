"""One writer per output folder: ``--out DIR`` is locked while a run or a campaign writes it.

The lock is ``DIR/.neuroadapt.lock``, a file holding the writer's pid and command, locked
with ``fcntl.flock`` (exclusive, non-blocking).  A second writer that finds it locked
refuses with an ``OutputError`` naming the process that holds it (the CLI: exit 2).
The kernel drops a flock when its process ends, however it ends (SIGKILL, a crash), so
a lock file left behind by a killed process, or by a power cut, is stale: it is not
locked, and the next writer takes it over (and says so on stderr).

Protocol (safe against a writer that removes the file as another opens it): open or
create, flock, then check that the path still names the file that was locked; if not,
start again.  The holder removes the file before it unlocks (``release``), so a folder
whose writer ended normally holds no lock file.

Linux and macOS (``fcntl``); elsewhere the lock is not taken (nothing refuses).
"""
import os
import sys
from pathlib import Path
from typing import Optional

LOCK_NAME = ".neuroadapt.lock"


def _holder(path: Path) -> str:
    try:
        text = path.read_text(errors="replace").strip()
    except OSError:
        return ""
    return text.splitlines()[0] if text else ""


class FolderLock:
    """The lock of one output folder; ``acquire`` or an OutputError, ``release`` at the end
    (also a context manager)."""

    def __init__(self, folder, what: str):
        self.folder, self.what = Path(folder), what
        self.path = self.folder / LOCK_NAME
        self.fd: Optional[int] = None
        self.took_over: Optional[str] = None     # the stale holder's line, if any

    def acquire(self) -> "FolderLock":
        from neuroadapt.scenarios.artifacts import OutputError
        try:
            import fcntl
        except ImportError:                      # not a POSIX system: no lock
            return self
        for _ in range(20):
            try:
                fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            except OSError as exc:
                raise OutputError(f"--out {self.folder}: cannot create the lock file {LOCK_NAME} "
                                  f"({exc.strerror})") from None
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                os.close(fd)
                holder = _holder(self.path)
                raise OutputError(f"--out {self.folder}: in use by another neuroadapt process"
                                  + (f" ({holder})" if holder else "")
                                  + "; wait for it to end, or use another --out") from None
            except OSError as exc:               # a file system without locks
                os.close(fd)
                raise OutputError(f"--out {self.folder}: cannot lock {LOCK_NAME} "
                                  f"({exc.strerror})") from None
            try:
                same = os.stat(self.path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                same = False
            if not same:                         # removed by its holder as we opened it
                os.close(fd)
                continue
            old = os.read(fd, 4096).decode("utf-8", "replace").strip()
            if old:
                self.took_over = old.splitlines()[0]
            line = (f"pid {os.getpid()}: {self.what}\n").encode("utf-8", "backslashreplace")
            os.lseek(fd, 0, os.SEEK_SET)
            os.ftruncate(fd, 0)
            os.write(fd, line)
            self.fd = fd
            if self.took_over:
                print(f"neuroadapt: note: --out {self.folder}: took over a stale lock "
                      f"({self.took_over}, no longer running)", file=sys.stderr)
            return self
        raise OutputError(f"--out {self.folder}: the lock file {LOCK_NAME} keeps changing; "
                          f"is another process writing there?")

    def release(self) -> None:
        if self.fd is None:
            return
        try:
            os.unlink(self.path)
        except OSError:
            pass
        os.close(self.fd)
        self.fd = None

    def __enter__(self):
        return self.acquire()

    def __exit__(self, *exc):
        self.release()
        return False


def holder_pid(folder) -> Optional[int]:
    """The pid written in ``folder``'s lock file (for tests and messages), or None."""
    line = _holder(Path(folder) / LOCK_NAME)
    try:
        return int(line.split(":", 1)[0].split()[1])
    except (IndexError, ValueError):
        return None
