# SPDX-License-Identifier: MIT
"""The independent high-precision oracle used by the tests: it lives in the
package (ffe.reference) so that `python -m ffe report` can use it too; it
never calls the C library."""
from ffe.reference import *  # noqa: F401,F403
from ffe.reference import DPS, Reference  # noqa: F401
