"""polysusp.predict: from a measured particle size distribution to phi_m and the flow curve.

:mod:`.reader` reads instrument tables, radius lists and ``.nc`` radius files into number
weights; :mod:`.estimates` computes the moments, the equivalent bidisperse system and the
three phi_m estimates (our map, Desmond & Weeks 2014, friction-scaled); :mod:`.report` prints
and draws them; :mod:`.validate` compares the map's predictions with the fitted phi_m of
the campaign's polydisperse cases. The command is ``polysusp predict`` (:mod:`.cli`), a
thin wrapper over :func:`.prediction.predict`.

The subpackage is callable: ``polysusp.predict(psd, phi=...)`` is
:func:`polysusp.api.predict` (the name ``polysusp.predict`` is bound to this subpackage as
soon as any of its modules is imported, so the interface function lives behind it).
"""

import sys as _sys
import types as _types

from .estimates import desmond_weeks, estimate, flow_curve, friction_scaled
from .reader import PSD, psd_moments, read_psd

__all__ = ["PSD", "desmond_weeks", "estimate", "flow_curve", "friction_scaled", "psd_moments",
           "read_psd"]


class _CallableModule(_types.ModuleType):
    """This subpackage, callable as :func:`polysusp.api.predict`."""

    def __call__(self, psd, **kwargs):
        """:func:`polysusp.api.predict` (see its docstring): :func:`.prediction.predict`
        with a missing map file an error."""
        from .prediction import predict

        return predict(psd, **{"if_missing": "error", **kwargs})


_sys.modules[__name__].__class__ = _CallableModule
