from ._strider import *  # noqa: F401,F403
from ._strider import BACKENDS as BACKENDS
