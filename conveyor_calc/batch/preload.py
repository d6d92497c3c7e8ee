"""Imported once by the local executor's fork server: the tasks and every module they import on
first use (the static pipeline and design checks, scipy behind the analytical method and the
dynamics, the workbook reader and writer, the dynamics with numba), the unit registry and the
command line's parser with its plugin commands, so that every forked task starts warm.

Why a list and not "whatever the task needs": several of these modules are imported lazily
(inside functions) to keep the command line's and the terminal UI's start-up short, so an
import of ``tasks`` alone leaves them out, and each forked task then paid 0.5 s importing
scipy again (measured: 1.2 s per design against 0.45 s in one process). The test
``test_batch_preload`` runs a task in the pool and fails if it imports any calculator or
scipy module the fork server does not already hold.
"""

import tomllib  # noqa: F401

import scipy.interpolate  # noqa: F401
import scipy.linalg  # noqa: F401
import scipy.optimize  # noqa: F401
import scipy.special  # noqa: F401

from .. import cli
from ..dynamics import scenarios  # noqa: F401
from ..formats import summary, toml_io  # noqa: F401
from ..static import defaults, design_checks, run  # noqa: F401
from ..static.methods import analytical, cema, iso5048  # noqa: F401
from ..workbook import reader, template, writer  # noqa: F401
from ..workbook.units import registry
from . import tasks  # noqa: F401

registry()
cli._parser()  # loads the plugin commands' modules (entry points) once
