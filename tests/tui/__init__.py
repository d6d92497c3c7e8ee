"""The TUI's tests.

pytest imports this folder as the package ``tui`` (``tests/`` has no ``__init__.py``, so
``tests/`` goes first on ``sys.path`` and this folder's name becomes the package name). That
hid the real ``tui`` package: ``tui.app`` and the rest were then found only through the
editable install's finder, in the checkout pip installed (/work/main), so in a git worktree
these tests ran main's TUI, not the code next to them. The real package's folder goes first
on this package's path: ``tui.app`` & co. are the code of this checkout.
"""

from pathlib import Path

__path__.insert(0, str(Path(__file__).resolve().parents[2] / "tui"))
