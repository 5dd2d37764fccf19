"""The compiled-kernel loader: built under CI, switchable, and honest about what runs."""

import os

import pytest

from coopsim import _native


def test_built_under_ci(monkeypatch):
    monkeypatch.delenv(_native.ENV_SWITCH, raising=False)
    # .ci/run installs a compiler and make test builds the extension: under CI a
    # missing or stale library is a failure, not a silent fall back to numpy.
    if os.environ.get("CI") and not _native.available():
        pytest.fail("compiled kernels missing under CI: " + _native.status())
    if not _native.available():
        pytest.skip(_native.status())
    assert _native.status().startswith("compiled kernels")


def test_switch_turns_them_off(monkeypatch):
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    assert _native.library() is None
    assert _native.status().startswith("numpy kernels")
    assert _native.ENV_SWITCH + "=0" in _native.status() or not _native.available()
    assert _native.kind() == "numpy"
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    assert _native.kind() == ("compiled" if _native.available() else "numpy")


@pytest.mark.parametrize("value", ["2", "abc", "yes", "true", "00"])
def test_an_unknown_switch_value_is_warned_about_once_and_means_1(value, monkeypatch):
    import warnings

    from coopsim import _native
    monkeypatch.setattr(_native, "_warned_settings", set())
    monkeypatch.setenv(_native.ENV_SWITCH, value)
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        kinds = [_native.kind() for _ in range(3)]
        _native.status()
    assert kinds == ["compiled" if _native.available() else "numpy"] * 3
    assert [str(w.message) for w in seen] == [
        f"{_native.ENV_SWITCH}={value}: not 0 (the numpy kernels) or 1 (the compiled ones), "
        "using 1"]
    assert seen[0].category is _native.SettingWarning


@pytest.mark.parametrize("value", ["0", "1", ""])
def test_the_known_switch_values_are_silent(value, monkeypatch):
    import warnings

    monkeypatch.setenv(_native.ENV_SWITCH, value)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert _native.kind() == ("numpy" if value == "0" or not _native.available()
                                  else "compiled")


def test_library_reports_expected_abi(monkeypatch):
    monkeypatch.delenv(_native.ENV_SWITCH, raising=False)
    if not _native.available():
        pytest.skip(_native.status())
    lib = _native.library()
    assert lib.coopsim_native_abi() == _native.ABI


def test_declare_and_ptr_contract():
    import numpy as np
    if not _native.available():
        assert _native.declare("coopsim_native_abi", []) is None
        return
    fn = _native.declare("coopsim_native_abi", [])
    assert fn() == _native.ABI
    a = np.zeros((3, 4))
    assert _native.ptr(a) == a.ctypes.data
    with pytest.raises(ValueError, match="C-contiguous"):
        _native.ptr(a[:, ::2])


def test_library_missing_a_kernel_is_not_used(monkeypatch):
    # a library built from older sources (a kernel missing) must not be loaded: the
    # callers would fail on the missing symbol instead of running numpy
    if not _native.available():
        pytest.skip(_native.status())
    monkeypatch.delenv(_native.ENV_SWITCH, raising=False)
    monkeypatch.setattr(_native, "KERNELS", _native.KERNELS + ("coopsim_not_there",))
    monkeypatch.setattr(_native, "_cache", {})
    assert _native.library() is None
    assert "missing coopsim_not_there" in _native.status()
    monkeypatch.setattr(_native, "_cache", {})   # the real library again for later tests


def test_kernel_is_declared_once_and_follows_the_switch(monkeypatch):
    monkeypatch.delenv(_native.ENV_SWITCH, raising=False)
    if not _native.available():
        assert _native.kernel("coopsim_native_abi", []) is None
        return
    fn = _native.kernel("coopsim_native_abi", [])
    assert fn() == _native.ABI
    assert _native.kernel("coopsim_native_abi", []) is fn
    monkeypatch.setenv(_native.ENV_SWITCH, "0")
    assert _native.kernel("coopsim_native_abi", []) is None


@pytest.mark.parametrize("compiled", [True, False])
def test_ptr_gives_numpys_address_for_every_kind_of_array(compiled, monkeypatch):
    # the library's addr (the buffer protocol in C) and the numpy fallback agree with
    # a.ctypes.data: float, int, bool, read-only, empty, a C-contiguous slice
    import numpy as np
    if compiled:
        if not _native.available():
            pytest.skip(_native.status())
        _native._load()
        assert _native._addr is not None
    else:
        monkeypatch.setattr(_native, "_addr", None)
    base = np.arange(40.0).reshape(8, 5)
    ro = np.zeros(6)
    ro.flags.writeable = False
    for a in (base, base[2:5], np.zeros(7, np.int64), np.ones(3, bool), np.zeros(5, np.uint8),
              np.zeros((0, 4)), ro, np.zeros(3, np.int32)):
        assert _native.ptr(a) == a.ctypes.data
    for bad in (base[:, ::2], base.T, np.broadcast_to(np.eye(4), (3, 4, 4))):
        with pytest.raises(ValueError, match="C-contiguous"):
            _native.ptr(bad)
