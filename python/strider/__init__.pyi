from ._strider import *  # noqa: F401,F403
from ._strider import BACKENDS as BACKENDS
from ._strider import FAMILIES as FAMILIES
from ._strider import ROBOTS as ROBOTS
