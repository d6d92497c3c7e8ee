"""The TUI's tests.

The folder is not called ``tests/tui``: ``tests/`` has no ``__init__.py``, so pytest puts
``tests/`` on ``sys.path`` and imports this folder as a top-level package named after it; as
``tui`` it hid the real ``tui`` package (in a git worktree the tests then ran the checkout pip
installed, not the code next to them). ``tui_app`` names nothing of the project.
"""
