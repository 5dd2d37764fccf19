"""coopsim's compiled kernels (C, vectorised over samples), when they were built.

The package installs with or without a C compiler: ``setup.py`` builds the extension
``coopsim._native._kernels`` as optional. Where it is missing, stale, or switched off
with the environment variable ``COOPSIM_NATIVE=0``, :func:`library` returns ``None`` and
every caller runs its numpy kernel instead; both give the same results (the tests
compare them). :func:`status` says which is in use and why.

The C kernels are plain functions on arrays, called through :mod:`ctypes` (one call per
batch, not per sample, so the call's microsecond of overhead does not matter).
"""

from __future__ import annotations

import ctypes
import os

# no numpy import here: `coopsim --version` asks kind() and must stay fast

#: Environment variable: ``0`` runs the numpy kernels even when the compiled ones exist.
ENV_SWITCH = "COOPSIM_NATIVE"

#: Calling-convention version this Python side expects (``coopsim_native_abi()`` in
#: ``module.c``); a library built from other sources is not used.
ABI = 9

#: Functions the library must export (a library built from older sources lacks some).
KERNELS = ("coopsim_fk", "coopsim_fk_frames", "coopsim_fk_jacobian", "coopsim_rhino_ik",
           "coopsim_chain_fk", "coopsim_chain_fk_frames", "coopsim_chain_fk_jacobian",
           "coopsim_ik_6r", "coopsim_rnea", "coopsim_torque_stats", "coopsim_object_load",
           "coopsim_interf_block", "coopsim_interf_motion", "coopsim_interf_object_motion",
           "coopsim_interf_rest", "coopsim_interf_box_floor", "coopsim_interf_open_intervals",
           "coopsim_interf_object_pass",
           "coopsim_ik_dls",
           "coopsim_twist_manip", "coopsim_fk_rates", "coopsim_chain_fk_rates",
           "coopsim_rigid_motion", "coopsim_pose_errors", "coopsim_kin_checks",
           "coopsim_phase_summary",
           "coopsim_constraint_max", "coopsim_path_eval", "coopsim_joint_move",
           "coopsim_wrench_peaks", "coopsim_unwrap_seed", "coopsim_digest",
           "coopsim_fk_motion", "coopsim_chain_fk_motion", "coopsim_spin_while")

_cache: dict = {}


class SettingWarning(UserWarning):
    """An environment setting (``COOPSIM_NATIVE``, ``COOPSIM_THREADS``) with a value
    coopsim does not know: the warning says which value is used instead. (Here, the
    lowest layer, so that every layer that reads a setting can warn with it.)"""


_warned_settings: set = set()


#: The settings warned about by :func:`warn_setting`.
SETTINGS = ("COOPSIM_NATIVE", "COOPSIM_THREADS")


def settings_warned_elsewhere() -> None:
    """Count the settings' current values as warned about in this process: a search's
    worker process, whose command has already checked the same environment and said
    it on one line (:func:`coopsim.layout.engine.check_search`)."""
    for name in SETTINGS:
        if os.environ.get(name) is not None:
            _warned_settings.add((name, os.environ[name]))


def warn_setting(name: str, value: str, why: str, used) -> None:
    """Warn (a :class:`SettingWarning`, once per process for each name and value) that
    the environment variable ``name`` has the unusable ``value``: ``why``, and ``used``
    is taken instead."""
    if (name, value) in _warned_settings:
        return
    _warned_settings.add((name, value))
    import warnings

    shown = value if value.isprintable() and len(value) <= 40 else repr(value[:40])
    warnings.warn(f"{name}={shown}: {why}, using {used}", SettingWarning, stacklevel=3)


def _load():
    if "lib" in _cache:
        return _cache["lib"], _cache["why"]
    lib, why = None, ""
    try:
        from coopsim._native import _kernels
    except ImportError as exc:
        why = f"compiled kernels not built ({exc}); reinstall with a C compiler"
    else:
        try:
            cand = ctypes.CDLL(_kernels.__file__)
            cand.coopsim_native_abi.restype = ctypes.c_int
            abi = cand.coopsim_native_abi()
        except (OSError, AttributeError) as exc:
            why = f"compiled kernels unusable ({exc})"
        else:
            missing = [k for k in KERNELS if not hasattr(cand, k)]
            if abi == ABI and not missing:
                lib = cand
                global _addr, _module
                _addr = getattr(_kernels, "addr", None)
                _module = _kernels
            else:
                what = f"ABI {abi}, expected {ABI}" if abi != ABI else \
                    "missing " + ", ".join(missing)
                why = f"compiled kernels are stale ({what}); reinstall coopsim"
    _cache["lib"], _cache["why"] = lib, why
    return lib, why


def switched_off() -> bool:
    """``COOPSIM_NATIVE=0`` now. Unset, empty or ``1``: the compiled kernels (when
    built); any other value is warned about once (:func:`coopsim.errors.warn_setting`)
    and read as ``1``."""
    v = os.environ.get(ENV_SWITCH)
    if v == "0":
        return True
    if v not in (None, "", "1"):
        warn_setting(ENV_SWITCH, v, "not 0 (the numpy kernels) or 1 (the compiled ones)", 1)
    return False


def library():
    """The loaded kernel library, or ``None`` (not built, stale, or switched off)."""
    if switched_off():
        return None
    return _load()[0]


def available() -> bool:
    """True if the compiled kernels are built and usable (whatever the switch says)."""
    return _load()[0] is not None


def status() -> str:
    """One line: which kernels run, and why."""
    lib, why = _load()
    if lib is None:
        return f"numpy kernels ({why})"
    if switched_off():
        return f"numpy kernels ({ENV_SWITCH}=0; compiled kernels available)"
    return "compiled kernels (C, vectorised: " + os.path.basename(lib._name) + ")"


def kind() -> str:
    """``"compiled"`` or ``"numpy"``: which kernels run now."""
    return "numpy" if library() is None else "compiled"


def declare(name: str, argtypes, restype=ctypes.c_int):
    """The library's function ``name`` with its ctypes signature set (``None`` if no
    library is loaded)."""
    lib = _load()[0]
    if lib is None:
        return None
    fn = getattr(lib, name)
    fn.argtypes = argtypes
    fn.restype = restype
    return fn


def kernel(name: str, argtypes, restype=ctypes.c_int):
    """The compiled kernel ``name``, declared once (see :func:`declare`), or ``None`` when
    the compiled kernels are not built or switched off (``COOPSIM_NATIVE=0``): what the
    kernels' modules ask before each batch."""
    if library() is None:
        return None
    fns = _cache.setdefault("fns", {})
    if name not in fns:
        fns[name] = declare(name, argtypes, restype)
    return fns[name]


#: ctypes type of an array argument: pass :func:`ptr` of a C-contiguous array.
PTR = ctypes.c_void_p


#: the library module's ``addr`` (the buffer protocol in C), once the library is loaded
_addr = None
#: the library as a Python module (its functions called as Python functions, not
#: through ctypes: ``module_function``), once it is loaded and current
_module = None


def module_function(name):
    """The library module's Python-callable function ``name`` (``module.c``), or None:
    the library not built, stale, or without it. Not switched off by COOPSIM_NATIVE
    (callers read the switch themselves, as for :func:`_load`'s library)."""
    _load()
    return getattr(_module, name, None)


def ptr(a):
    """Address of a C-contiguous array's data (the caller keeps ``a`` alive)."""
    f = _addr
    if f is not None:
        return f(a)
    if not a.flags.c_contiguous:
        raise ValueError("native kernels need C-contiguous arrays")
    return a.ctypes.data
