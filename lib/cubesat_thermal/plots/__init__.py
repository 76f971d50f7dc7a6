"""One function per paper figure, all in one style (see :mod:`.style`).

Each function returns a matplotlib figure and takes the library's objects and SI
values; axes are labelled in the units readers use (degrees, minutes, °C, km).
"""

from .style import FACE_COLORS, SOURCE_COLORS, new_figure
from .spacecraft import face_table_rows, spacecraft_figure
from .orbit_geometry import *  # noqa: F401,F403
from .solar import *  # noqa: F401,F403
from .earth_ir import *  # noqa: F401,F403
from .albedo import *  # noqa: F401,F403
from .temperature import *  # noqa: F401,F403
from .linearisation import *  # noqa: F401,F403
from .fourier_modes import *  # noqa: F401,F403
from .orbit_sun import *  # noqa: F401,F403
from .beta_year import *  # noqa: F401,F403
from .extremes import *  # noqa: F401,F403
from .beyond import *  # noqa: F401,F403
