"""Files and folders written whole or not at all: a temporary name beside the target, then a
rename. The one helper every writer of graspkit uses."""

from __future__ import annotations

import os
import shutil
import uuid
from collections.abc import Callable
from pathlib import Path

__all__ = ["atomic_file", "atomic_folder", "atomic_text"]


def _temporary(target: Path, suffix: str) -> Path:
    """A unique hidden name in the target's folder (same file system, so the rename is atomic)."""
    return target.with_name(f".{target.name}.{uuid.uuid4().hex[:12]}{suffix}")


def atomic_file(path: str | Path, write: Callable[[Path], object]) -> Path:
    """Call ``write(tmp)`` to write a file, flush it to disk, then rename it to ``path``.

    An existing file is replaced; on any error the temporary file is removed and the target is
    left as it was. The file gets the usual umask-governed permissions.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = _temporary(target, ".tmp")
    try:
        write(tmp)
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)
    return target


def atomic_text(path: str | Path, text: str) -> Path:
    """Write UTF-8 text atomically (see :func:`atomic_file`)."""
    return atomic_file(path, lambda tmp: tmp.write_text(text, "utf-8"))


def atomic_folder(path: str | Path, fill: Callable[[Path], object]) -> Path:
    """Call ``fill(tmp_dir)`` on an empty hidden folder, then rename it to ``path``.

    An existing folder of that name is replaced last (moved aside, the new one renamed in, the
    old one deleted; restored if the rename fails), so a crash never leaves a half folder that
    looks whole.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = _temporary(target, ".tmp")
    tmp.mkdir()
    try:
        fill(tmp)
        if not target.exists():
            os.replace(tmp, target)
            return target
        old = _temporary(target, ".old")
        os.replace(target, old)
        try:
            os.replace(tmp, target)
        except BaseException:
            os.replace(old, target)
            raise
        shutil.rmtree(old, ignore_errors=True)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return target
