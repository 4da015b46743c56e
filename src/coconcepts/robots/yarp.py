"""Recordings from YARP ``yarpdatadumper`` folders (the iCub's usual way to record).

The dumper writes one folder per port (the port's name, ``/icub/skin/left_hand_comp`` ->
``icub/skin/left_hand_comp/``) holding ``info.log`` (``Type: Bottle;``, ``Stamp: rx;`` ...)
and ``data.log``, one line per message::

    <packet id> <time stamp> [<second time stamp>] <content>

where the content is the Bottle as text (``Type: Bottle``), or the name of the file the
dumper wrote the image to (``00000012.float [mflt]`` for ``Type: Depth``). With ``Stamp:
tx+rx`` there are two stamps; the first (the sender's) is used. What each sense accepts:

- tactile, joints: a Bottle of numbers (a skin port, an arm's ``state:o``); two groups of
  indices, each averaged. Tactile defaults to the iCub hand's index fingertip (taxels 0-11)
  and middle fingertip (12-23); joints default to values 0 and 1.
- audio: a Bottle of numbers per message, either a ``yarp::sig::Sound`` as the dumper sees
  it (samples, channels, bytes per sample, rate, then the list of 16-bit samples, one
  channel after the other; the rate is taken from it) or plain samples (scaled by the
  mapping's ``audio.encoding``, channels interleaved).
- cloud: a Bottle of numbers ``x y z x y z ...`` (nested lists allowed), or a depth dump
  (``Type: Depth`` / ``DepthCompressed``: ``.float`` / ``.floatzip`` files, metres times
  ``cloud.depth_scale``) turned into points with the pinhole ``cloud.intrinsics``.
- marker: a Bottle holding the text ``start <object>`` or ``end``.

Colour images, videos, and ``yarp::sig::PointCloud`` (binary, not a Bottle) are not read.
"""

from __future__ import annotations

import math
import re
import warnings
import zlib
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ..data.recordings import Recording
from ..errors import CoconceptsWarning
from .episodes import as_mapping, read_recordings, write_recordings
from .mapping import AUDIO_ENCODINGS, AudioSpec, CloudSpec, RobotLogError, RobotMapping, StreamSpec

__all__ = ["import_yarp_dump", "read_yarp_dump"]

#: Taxels of the iCub hand skin port (``/icub/skin/<side>_hand_comp``) per fingertip.
ICUB_FINGERTIPS = {"index": tuple(range(0, 12)), "middle": tuple(range(12, 24)),
                   "ring": tuple(range(24, 36)), "little": tuple(range(36, 48)),
                   "thumb": tuple(range(48, 60))}
_NOT_IN_FOLDER_NAMES = ":*?|><"
_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|[()]|[^\s()"]+')
_HEADER_LINES = ("Type:", "Stamp:", "Source:")
#: The largest depth image read (a 4K sensor has 8.3 million pixels): 64 MB of float32. A
#: header asking for more is refused before anything is allocated or inflated.
MAX_DEPTH_PIXELS = 1 << 24
#: The deepest nesting of a Bottle read: a robot's messages nest a few lists deep, and the
#: nested lists are flattened by recursion, which a line of 100,000 '(' would exhaust.
MAX_BOTTLE_DEPTH = 32


def read_yarp_dump(dump_dir: str | Path, mapping: RobotMapping | Mapping | str | Path
                   ) -> list[Recording]:
    """Read one recording per episode from a folder of ``yarpdatadumper`` dumps.

    Parameters
    ----------
    dump_dir : path-like
        The folder the dumpers ran in: each port's dump is the sub-folder named like the port.
    mapping : RobotMapping, dict or path-like
        The ports (``cloud.port``, ...), the sample rate, the crop box, the episodes.

    Raises
    ------
    RobotLogError
        Naming the dump file, the port and the time: a missing port folder, an unsupported
        dump type, a line that is not numbers, an episode outside the dump or without data.
    """
    mapping = as_mapping(mapping)
    return read_recordings(_Dump(Path(dump_dir), mapping), mapping)


def import_yarp_dump(dump_dir: str | Path, mapping: RobotMapping | Mapping | str | Path,
                     out_dir: str | Path) -> list[Path]:
    """Read dumps with :func:`read_yarp_dump` and write one recordings folder per episode."""
    return write_recordings(read_yarp_dump(dump_dir, mapping), out_dir)


class _Port:
    """One port's dump: its type and its lines' times and contents (absolute seconds)."""

    def __init__(self, root: Path, name: str) -> None:
        self.name = name
        relative = "".join("_" if c in _NOT_IN_FOLDER_NAMES else c for c in name.lstrip("/"))
        self.folder = root / relative
        self.data_file = str(self.folder / "data.log")
        if not (self.folder / "data.log").is_file():
            raise RobotLogError(f"no dump of this port ({self.data_file} is missing)",
                                file=str(root), port=name)
        self.kind, n_stamps = "Bottle", 1
        info = self.folder / "info.log"
        # Older dumpers wrote no info.log but "Type:" and "Source:" lines into data.log.
        header = info.read_text(errors="replace").splitlines() if info.is_file() else []
        data = (self.folder / "data.log").read_text(errors="replace").splitlines()
        for line in header + [x for x in data[:3] if x.startswith(_HEADER_LINES)]:
            if line.startswith("Type:"):
                self.kind = line[5:].strip().split(";")[0].split(":")[0].strip()
            elif line.startswith("Stamp:"):
                n_stamps = 2 if "tx+rx" in line else 1
        times, self.contents = [], []
        for number, line in enumerate(data, start=1):
            if line.startswith(_HEADER_LINES) or not line.strip():
                continue
            parts = line.split(None, 1 + n_stamps)
            try:
                if not parts[0].isdigit():
                    raise ValueError
                stamp = float(parts[1])
            except (ValueError, IndexError):
                raise RobotLogError(f"line {number} is not '<packet id> <time stamp> ...': "
                                    f"{line[:60]!r}", file=self.data_file, port=name) from None
            if not math.isfinite(stamp):
                raise RobotLogError(f"line {number}: the time stamp {parts[1][:20]!r} is not a finite "
                                    "number", file=self.data_file, port=name)
            times.append(stamp)
            self.contents.append(parts[1 + n_stamps] if len(parts) > 1 + n_stamps else "")
        self.times = np.asarray(times, dtype=float)
        backwards = np.flatnonzero(np.diff(self.times) < 0)
        if len(backwards):
            # Stamps are the sender's; lines are in arrival order, which a network can shuffle.
            order = np.argsort(self.times, kind="stable")
            self.times = self.times[order]
            self.contents = [self.contents[i] for i in order]
            warnings.warn(f"{self.data_file}, port {name}: {len(backwards)} time stamp(s) run backwards "
                          "(lines out of order); the lines are sorted by time stamp",
                          CoconceptsWarning, stacklevel=2)

    def window(self, start: float, end: float) -> list[tuple[float, str]]:
        keep = np.flatnonzero((self.times >= start) & (self.times < end))
        return [(float(self.times[i]), self.contents[i]) for i in keep]


class _Dump:
    """The dumps of the mapping's ports, seen as a :class:`LogSource`."""

    label = "port"

    def __init__(self, root: Path, mapping: RobotMapping) -> None:
        if not root.is_dir():
            raise RobotLogError("no such dump folder", file=str(root))
        self.file, self.root = str(root), root
        names = [getattr(mapping, role).source for role in ("cloud", "audio", "tactile", "joints")]
        names = [n for n in (*names, mapping.marker) if n is not None]
        self.ports = {name: _Port(root, name) for name in dict.fromkeys(names)}
        stamped = [p.times for p in self.ports.values() if len(p.times)]
        self.epoch = min(t.min() for t in stamped) if stamped else 0.0
        self.duration = max(t.max() for t in stamped) - self.epoch if stamped else 0.0

    def _lines(self, name: str, start: float, end: float) -> list[tuple[float, str]]:
        return [(t - self.epoch, text)
                for t, text in self.ports[name].window(start + self.epoch, end + self.epoch)]

    def _numbers(self, name: str, time: float, text: str) -> np.ndarray:
        try:
            return np.asarray(_flatten(_parse_bottle(text)), dtype=float)
        except ValueError as exc:
            raise RobotLogError(f"not a Bottle of numbers ({exc}): {text[:60]!r}",
                                file=self.ports[name].data_file, port=name, time=time) from None

    def _check_kind(self, name: str, allowed: tuple[str, ...], role: str) -> str:
        kind = self.ports[name].kind
        if kind not in allowed:
            raise RobotLogError(f"a dump of type {kind} is not supported for the {role} "
                                f"(supported: {', '.join(allowed)})",
                                file=self.ports[name].data_file, port=name)
        return kind

    def clouds(self, spec: CloudSpec, start: float, end: float) -> list[tuple[float, np.ndarray]]:
        name = spec.source
        kind = self._check_kind(name, ("Bottle", "Depth", "DepthCompressed"), "cloud")
        clouds = []
        for time, text in self._lines(name, start, end):
            if kind == "Bottle":
                values = self._numbers(name, time, text)
                if len(values) % 3:
                    raise RobotLogError(f"{len(values)} numbers are not x y z triples",
                                        file=self.ports[name].data_file, port=name, time=time)
                clouds.append((time, values.reshape(-1, 3)))
            else:
                clouds.append((time, self._depth_points(name, spec, time, text)))
        return clouds

    def _depth_points(self, name: str, spec: CloudSpec, time: float, text: str) -> np.ndarray:
        port = self.ports[name]
        file_name = (text.split() or [""])[0]
        if spec.intrinsics is None:
            raise RobotLogError("a depth dump needs the camera's 'cloud.intrinsics' (fx, fy, "
                                "cx, cy) in the mapping", file=port.data_file, port=name)
        # The dumper names a file of its own folder; anything else ("../x") is not read.
        if Path(file_name).name != file_name or file_name in ("", ".", "..") or "\\" in file_name:
            raise RobotLogError(f"the depth file {file_name[:60]!r} is not a file name of the port's "
                                "dump folder", file=port.data_file, port=name, time=time)
        path = port.folder / file_name
        try:
            depth = _read_depth_image(path)
        except (OSError, ValueError, zlib.error) as exc:
            raise RobotLogError(f"depth image unreadable ({exc})", file=str(path), port=name,
                                time=time) from None
        fx, fy, cx, cy = spec.intrinsics
        rows, cols = np.indices(depth.shape)
        z = depth.astype(np.float64) * spec.depth_scale
        valid = np.isfinite(z) & (z > 0)
        z, rows, cols = z[valid], rows[valid], cols[valid]
        return np.stack([(cols - cx) * z / fx, (rows - cy) * z / fy, z], axis=1)

    def sound(self, spec: AudioSpec, start: float, end: float) -> tuple[list[np.ndarray], int | None]:
        name = spec.source
        self._check_kind(name, ("Bottle",), "audio")
        chunks, rates = [], set()
        for time, text in self._lines(name, start, end):
            items = _parse_bottle_or_fail(text, self.ports[name], time)
            header = items[:4]
            if len(items) == 5 and isinstance(items[4], list) and _all_numbers(header):
                samples, rate = _yarp_sound(header, _flatten(items[4]))
                if samples is None:
                    raise RobotLogError("a yarp::sig::Sound whose header does not match its "
                                        "samples", file=self.ports[name].data_file, port=name,
                                        time=time)
                rates.add(rate)
            else:
                values = self._numbers(name, time, text)
                if len(values) % spec.channels:
                    raise RobotLogError(f"{len(values)} samples are not whole frames of "
                                        f"{spec.channels} channels",
                                        file=self.ports[name].data_file, port=name, time=time)
                scale = AUDIO_ENCODINGS[spec.encoding][1]
                values = values - 128.0 if spec.encoding == "u8" else values
                samples = (values / scale).reshape(-1, spec.channels).mean(axis=1)
            chunks.append(samples)
        if len(rates) > 1:
            raise RobotLogError(f"the sound changes rate ({sorted(rates)} Hz)",
                                file=self.ports[name].data_file, port=name, time=(start, end))
        return chunks, (rates.pop() if rates else None)

    def stream(self, spec: StreamSpec, role: str, start: float, end: float
               ) -> tuple[np.ndarray, np.ndarray, tuple[str, str]]:
        name = spec.source
        self._check_kind(name, ("Bottle",), role)
        selection = spec.selection or (
            (ICUB_FINGERTIPS["index"], ICUB_FINGERTIPS["middle"]) if role == "tactile"
            else ((0,), (1,)))
        if any(isinstance(item, str) for group in selection for item in group):
            raise RobotLogError("a YARP port carries no joint names: choose values by index",
                                file=self.file, port=name, key=f"{role}.names")
        times, rows = [], []
        for time, text in self._lines(name, start, end):
            values = self._numbers(name, time, text)
            top = max(max(group) for group in selection)
            if top >= len(values):
                raise RobotLogError(f"index {top} is out of range: the line holds {len(values)} "
                                    "values", file=self.ports[name].data_file, port=name,
                                    time=time)
            times.append(time)
            rows.append([values[list(group)].mean() for group in selection])
        columns = tuple("+".join(f"joint_{i}" for i in group) for group in selection)
        return np.asarray(times), np.asarray(rows, dtype=float).reshape(-1, 2), columns

    def markers(self, source: str) -> list[tuple[float, str]]:
        port = self.ports[source]
        self._check_kind(source, ("Bottle",), "marker")
        return [(time, " ".join(str(v) for v in _flatten(
                    _parse_bottle_or_fail(text, port, time), numbers=False)))
                for time, text in self._lines(source, 0.0, np.inf)]


def _read_depth_image(path: Path) -> np.ndarray:
    """A ``.float`` / ``.floatzip`` depth image: height, width (uint64), then float32 pixels."""
    with open(path, "rb") as handle:
        header = handle.read(16)
        if len(header) < 16:
            raise ValueError("shorter than its 16-byte header")
        height, width = (int(v) for v in np.frombuffer(header, dtype="<u8"))
        if height * width > MAX_DEPTH_PIXELS:
            raise ValueError(f"its header asks for {height:,} x {width:,} pixels; at most "
                             f"{MAX_DEPTH_PIXELS:,} are read")
        size = height * width * 4
        if path.suffix == ".floatzip":
            inflater = zlib.decompressobj()
            # Inflated no further than the header's size (plus one byte, to tell if there is more).
            body = inflater.decompress(handle.read(), size + 1)
            if len(body) > size or inflater.unconsumed_tail:
                raise ValueError("inflates to more than its header's size")
        else:
            body = handle.read(size)
    if len(body) != size:
        raise ValueError(f"holds {len(body):,} bytes of pixels, its header says {size:,}")
    return np.frombuffer(body, dtype="<f4").reshape(height, width)


def _parse_bottle(text: str) -> list:
    """A Bottle's text form as nested lists of floats and strings."""
    stack: list[list] = [[]]
    for token in _TOKEN.findall(text):
        if token == "(":
            if len(stack) > MAX_BOTTLE_DEPTH:
                raise ValueError(f"nested deeper than {MAX_BOTTLE_DEPTH} levels")
            stack.append([])
        elif token == ")":
            if len(stack) == 1:
                raise ValueError("unbalanced ')'")
            inner = stack.pop()
            stack[-1].append(inner)
        elif token.startswith('"'):
            stack[-1].append(token[1:-1])
        else:
            try:
                stack[-1].append(float(token))
            except ValueError:
                stack[-1].append(token)
    if len(stack) != 1:
        raise ValueError("unbalanced '('")
    return stack[0]


def _parse_bottle_or_fail(text: str, port: _Port, time: float) -> list:
    try:
        return _parse_bottle(text)
    except ValueError as exc:
        raise RobotLogError(f"not a Bottle ({exc}): {text[:60]!r}", file=port.data_file,
                            port=port.name, time=time) from None


def _flatten(items: list, *, numbers: bool = True) -> list:
    flat = []
    for item in items:
        if isinstance(item, list):
            flat.extend(_flatten(item, numbers=numbers))
        elif numbers and isinstance(item, str):
            raise ValueError(f"{item!r} is not a number")
        else:
            flat.append(item)
    return flat


def _all_numbers(items: list) -> bool:
    return len(items) == 4 and all(isinstance(v, float) and math.isfinite(v) and v == int(v) for v in items)


def _yarp_sound(header: list, samples: list) -> tuple[np.ndarray | None, int]:
    """Mono samples from a ``yarp::sig::Sound`` read as a Bottle; ``None`` if inconsistent."""
    n_samples, second, third, rate = (int(v) for v in header)
    # YARP releases disagree on the order of the channel count and the bytes per sample.
    channels, width = (second, third) if n_samples * second == len(samples) else (third, second)
    if n_samples * channels != len(samples) or width not in (1, 2):
        return None, rate
    data = np.asarray(samples, dtype=np.float64).reshape(channels, n_samples)
    data = (data - 128.0) / 128.0 if width == 1 else data / 32768.0
    return data.mean(axis=0), rate
