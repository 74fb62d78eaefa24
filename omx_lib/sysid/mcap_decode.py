"""Batch decoding of an MCAP file's messages: numpy over many chunks at once, not Python per message.

The file is walked record by record at the top level only (a handful of records per chunk). A
chunk's messages are found through the chunk's MessageIndex records (offset and log time of
every message, read with np.frombuffer); the gaps between indexed messages (the Schema and
Channel records a writer puts in its first chunk, or a chunk without an index) are walked one
record at a time. Chunks are gathered into batches of about BATCH_BYTES of decompressed data, and
each batch's messages are decoded per topic:

- `foxglove.JointStates` (protobuf): messages whose joint fields have the byte layout of the
  batch's template message (same names, same fields present: proto3 leaves out a value that is
  exactly 0.0) are decoded by one gather of their doubles; any other message goes through the
  protobuf library. Both give the same float64 values (tests/test_sysid_log.py checks it byte for
  byte).
- JSON messages: one `json.loads` of the batch's payloads joined into one array.

A file that ends mid-record yields every batch before the cut and then raises `Truncated`.
"""

from __future__ import annotations

import json
import struct
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from io import BytesIO
from typing import BinaryIO

import lz4.frame
import numpy as np
import zstandard
from foxglove_schemas_protobuf.JointStates_pb2 import JointStates
from mcap.data_stream import ReadDataStream
from mcap.records import Channel, Metadata, Schema
from numpy.lib.stride_tricks import sliding_window_view

MAGIC = b"\x89MCAP0\r\n"
OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK, OP_MESSAGE_INDEX, OP_METADATA, OP_DATA_END = (
    0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x0C, 0x0F,
)  # fmt: skip
MESSAGE_HEADER = 2 + 4 + 8 + 8  # channel id, sequence, log time, publish time
BATCH_BYTES = 8 << 20
JOINT_COLUMNS = ("position", "velocity", "effort")  # the decoded row: J of each
_JOINT_STATE = JointStates.DESCRIPTOR.fields_by_name["joints"].message_type
# fixed64 tag byte of each double field of JointState -> its block in the row (acceleration: read, not kept)
DOUBLE_TAGS = {(f.number << 3) | 1: JOINT_COLUMNS.index(f.name) if f.name in JOINT_COLUMNS else -1
               for f in _JOINT_STATE.fields if f.type == f.TYPE_DOUBLE}  # fmt: skip
NAME_TAG = (_JOINT_STATE.fields_by_name["name"].number << 3) | 2
JOINTS_TAG = (JointStates.DESCRIPTOR.fields_by_name["joints"].number << 3) | 2
STAMP_TAG = (JointStates.DESCRIPTOR.fields_by_name["timestamp"].number << 3) | 2


class Truncated(Exception):
    """The file ends mid-record; the batches before the cut were yielded."""


@dataclass
class Batch:
    """The messages of one batch per channel id: payload offsets/lengths into `data`, log times (ns)."""

    data: np.ndarray  # uint8, the batch's decompressed chunks (and loose messages) back to back
    offsets: dict[int, list[np.ndarray]] = field(default_factory=dict)
    lengths: dict[int, list[np.ndarray]] = field(default_factory=dict)
    log_times: dict[int, list[np.ndarray]] = field(default_factory=dict)

    def channel(self, channel_id: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(payload offsets, payload lengths, log times) of a channel's messages, in file order."""
        if channel_id not in self.offsets:
            empty = np.zeros(0, np.int64)
            return empty, empty, empty
        off, length, t = (np.concatenate(d[channel_id]) for d in (self.offsets, self.lengths, self.log_times))
        order = np.argsort(off, kind="stable")
        return off[order], length[order], t[order]


class McapBatches:
    """Walk an MCAP stream: `schemas`, `channels` and `metadata` fill in as records are met;
    iterating yields `Batch`es. Raises Truncated (after the last whole batch) on a cut file and
    ValueError on one that is not MCAP."""

    def __init__(self, f: BinaryIO, batch_bytes: int = BATCH_BYTES) -> None:
        self.f = f
        self.batch_bytes = batch_bytes
        self.schemas: dict[int, Schema] = {}
        self.channels: dict[int, Channel] = {}
        self.metadata: dict[str, dict[str, str]] = {}
        self._parts: list[bytes] = []
        self._size = 0
        self._entries: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]] = []  # channel, offset, length, time

    def __iter__(self) -> Iterator[Batch]:
        if self.f.read(len(MAGIC)) != MAGIC:
            raise ValueError("no MCAP magic at the start")
        chunk: bytes | None = None
        indexed: list[tuple[int, np.ndarray, np.ndarray]] = []
        while True:
            record = self._read_record()
            if record is None:  # cut: what was read whole is kept (a chunk whose index was cut is walked)
                if chunk is not None:
                    self._add_chunk(chunk, indexed)
                if self._size:
                    yield self._take()
                raise Truncated(self.cut)
            op, body = record
            if op != OP_MESSAGE_INDEX and chunk is not None:
                self._add_chunk(chunk, indexed)
                chunk, indexed = None, []
                if self._size >= self.batch_bytes:
                    yield self._take()
            if op == OP_CHUNK:
                chunk = _decompress(body)
            elif op == OP_MESSAGE_INDEX:
                channel_id, size = struct.unpack_from("<HI", body)
                pairs = np.frombuffer(body, "<u8", count=size // 8, offset=6).reshape(-1, 2)
                indexed.append((channel_id, pairs[:, 1].astype(np.int64), pairs[:, 0].astype(np.int64)))
            elif op in (OP_FOOTER, OP_DATA_END):
                if self._size:
                    yield self._take()
                return
            else:
                self._record(op, body, None, 0)

    def _read_record(self) -> tuple[int, bytes] | None:
        """(opcode, body) of the next top-level record, or None (and `cut` says where) at a cut."""
        head = self.f.read(9)
        if len(head) < 9:
            self.cut = "the file ends without a footer" if not head else "cut in a record header"
            return None
        op, length = head[0], struct.unpack_from("<Q", head, 1)[0]
        body = self.f.read(length)
        if len(body) < length:
            self.cut = f"cut in a record of {length} bytes"
            return None
        return op, body

    def _record(self, op: int, body: bytes, part: np.ndarray | None, base: int) -> None:
        """A record outside the message index: schema, channel, metadata or a loose message."""
        if op == OP_SCHEMA:
            s = Schema.read(ReadDataStream(BytesIO(body)))
            self.schemas[s.id] = s
        elif op == OP_CHANNEL:
            c = Channel.read(ReadDataStream(BytesIO(body)))
            self.channels[c.id] = c
        elif op == OP_METADATA:
            m = Metadata.read(ReadDataStream(BytesIO(body)))
            self.metadata[m.name] = m.metadata
        elif op == OP_MESSAGE:
            channel_id, _, log_time = struct.unpack_from("<HIQ", body)
            if part is None:  # a message outside any chunk becomes a part of its own
                base = self._size
                self._parts.append(body)
                self._size += len(body)
                start = base
            else:
                start = base - len(body)  # `base`: the end of this record's body in the batch
            one = (np.array([start + MESSAGE_HEADER]), np.array([len(body) - MESSAGE_HEADER]), np.array([log_time]))
            self._entries.append((channel_id, *one))

    def _add_chunk(self, raw: bytes, indexed: list[tuple[int, np.ndarray, np.ndarray]]) -> None:
        base = self._size
        self._parts.append(raw)
        self._size += len(raw)
        buf = np.frombuffer(raw, np.uint8)
        starts = np.concatenate([o for _, o, _ in indexed]) if indexed else np.zeros(0, np.int64)
        if starts.size and (starts.max() + 9 > buf.size or np.any(buf[starts] != OP_MESSAGE)):
            raise ValueError("a message index points outside its chunk or at no message")
        lengths = _u64_at(buf, starts + 1)
        for channel_id, offset, log_time in indexed:
            n = offset.size
            self._entries.append((channel_id, base + offset + 9 + MESSAGE_HEADER, lengths[:n] - MESSAGE_HEADER, log_time))
            lengths = lengths[n:]
        # Records between (or instead of) indexed messages: walked one by one.
        order = np.sort(starts)
        ends = order + 9 + _u64_at(buf, order + 1)
        gap_from = np.concatenate([[0], ends])
        gap_to = np.concatenate([order, [buf.size]])
        for a, b in zip(gap_from[gap_from < gap_to].tolist(), gap_to[gap_from < gap_to].tolist(), strict=True):
            while a < b:
                op, length = raw[a], struct.unpack_from("<Q", raw, a + 1)[0]
                self._record(op, raw[a + 9 : a + 9 + length], buf, base + a + 9 + length)
                a += 9 + length

    def _take(self) -> Batch:
        data = np.frombuffer(b"".join([*self._parts, bytes(8)]), np.uint8)  # the padding: 8-byte reads at the end
        batch = Batch(data)
        for channel_id, offset, length, log_time in self._entries:
            batch.offsets.setdefault(channel_id, []).append(offset)
            batch.lengths.setdefault(channel_id, []).append(length)
            batch.log_times.setdefault(channel_id, []).append(log_time)
        self._parts, self._size, self._entries = [], 0, []
        return batch


def _decompress(body: bytes) -> bytes:
    """A Chunk record's body -> its records, decompressed."""
    uncompressed_size = struct.unpack_from("<Q", body, 16)[0]
    (name_len,) = struct.unpack_from("<I", body, 28)
    compression = body[32 : 32 + name_len].decode()
    (data_len,) = struct.unpack_from("<Q", body, 32 + name_len)
    data = body[40 + name_len : 40 + name_len + data_len]
    if compression == "zstd":
        return zstandard.ZstdDecompressor().decompress(data, max_output_size=uncompressed_size)
    if compression == "lz4":
        return lz4.frame.decompress(data)
    if compression == "":
        return bytes(data)
    raise ValueError(f"chunk compression {compression!r} is not zstd, lz4 or none")


def _u64_at(buf: np.ndarray, at: np.ndarray) -> np.ndarray:
    """Little-endian uint64 at each byte offset `at` of `buf`, as int64."""
    return _gather(buf, at, 8).view("<u8")[:, 0].astype(np.int64)


def _gather(buf: np.ndarray, offsets: np.ndarray, width: int) -> np.ndarray:
    """(n, width) copy of the bytes at each offset: one row copy each (a window view, not a
    per-byte index, which is ~100x slower)."""
    if offsets.size == 0:
        return np.zeros((0, width), np.uint8)
    return sliding_window_view(buf, width)[offsets]


# --- foxglove.JointStates ------------------------------------------------------------------------------------------


def _joints_start(buf: np.ndarray, offsets: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """Offset of the first `joints` field: after the leading timestamp field (tag 0x0a, length < 128)."""
    has_stamp = (lengths >= 2) & (buf[np.minimum(offsets, buf.size - 1)] == STAMP_TAG)
    stamp_len = np.where(has_stamp, buf[np.minimum(offsets + 1, buf.size - 1)].astype(np.int64), -2)
    return np.where(has_stamp & (stamp_len < 128), offsets + 2 + stamp_len, offsets)


def _template_layout(template: bytes, names: list[str]) -> tuple[np.ndarray, np.ndarray] | None:
    """(byte offsets, row columns) of the template's doubles (column -1: not kept), or None when the
    template is not plain `joints` fields of these names in order."""
    value_at, column = [], []
    i, j = 0, 0
    while i < len(template):
        if template[i] != JOINTS_TAG or j >= len(names):
            return None
        size, i = _varint(template, i + 1)
        end = i + size
        want = names[j].encode()
        if len(want) > 127 or template[i : i + 2 + len(want)] != bytes([NAME_TAG, len(want)]) + want:
            return None
        i += 2 + len(want)
        while i < end:
            if template[i] not in DOUBLE_TAGS:
                return None
            block = DOUBLE_TAGS[template[i]]
            value_at.append(i + 1)
            column.append(block * len(names) + j if block >= 0 else -1)
            i += 9
        if i != end:
            return None
        j += 1
    if j != len(names):
        return None
    return np.array(value_at), np.array(column)


def _varint(b: bytes, i: int) -> tuple[int, int]:
    value, shift = 0, 0
    while True:
        byte = b[i]
        value |= (byte & 0x7F) << shift
        i += 1
        if byte < 0x80:
            return value, i
        shift += 7


def decode_joint_states(
    buf: np.ndarray, offsets: np.ndarray, lengths: np.ndarray, names: list[str], on_names: Callable[[list[str]], None]
) -> np.ndarray:
    """(n, 3 J) float64 rows [position, velocity, effort] (0.0 where a field is absent) of the
    foxglove.JointStates payloads at `offsets`. `on_names(got)` is called for a message whose joint
    names are not `names` (it should raise)."""
    n, width = offsets.size, len(JOINT_COLUMNS) * len(names)
    out = np.zeros((n, width))
    if n == 0:
        return out
    starts = _joints_start(buf, offsets, lengths)
    sizes = offsets + lengths - starts
    done = np.zeros(n, bool)
    # Template: the longest joints part (every field present); all rows of that size and bytes are decoded at once.
    k = int(np.argmax(sizes))
    template = buf[starts[k] : starts[k] + sizes[k]]
    layout = _template_layout(template.tobytes(), names)
    same_size = np.flatnonzero(sizes == sizes[k])
    if layout is not None and same_size.size:
        value_at, column = layout
        # Rows compared 8 bytes at a time: the template's fixed bytes (names, tags) must all match.
        words = -(-template.size // 8)
        fixed = np.zeros(8 * words, np.uint8)
        fixed[: template.size] = 0xFF
        fixed[(value_at[:, None] + np.arange(8)).ravel()] = 0
        expect = np.zeros(8 * words, np.uint8)
        expect[: template.size] = template
        rows = _gather(buf, starts[same_size], 8 * words)
        values = np.empty((same_size.size, value_at.size))
        for v, at in enumerate(value_at.tolist()):  # one strided (unaligned) read per value: no byte index
            values[:, v] = np.ndarray((same_size.size,), "<f8", buffer=rows, offset=at, strides=(rows.strides[0],))
        rows64 = rows.view("<u8")  # now compared in place, 8 bytes at a time
        np.bitwise_xor(rows64, expect.view("<u8"), out=rows64)
        np.bitwise_and(rows64, fixed.view("<u8"), out=rows64)
        match = ~rows64.any(axis=1)
        hit = same_size[match]
        kept = column >= 0
        if hit.size == n:
            out[:, column[kept]] = values[:, kept]
        else:
            out[hit[:, None], column[kept]] = values[match][:, kept]
        done[hit] = True
    msg = JointStates()
    for i in np.flatnonzero(~done).tolist():
        msg.ParseFromString(buf[offsets[i] : offsets[i] + lengths[i]].tobytes())
        got = [js.name for js in msg.joints]
        if got != names:
            on_names(got)
        for f, attr in enumerate(JOINT_COLUMNS):
            out[i, f * len(names) : (f + 1) * len(names)] = [getattr(js, attr) for js in msg.joints]
    return out


def decode_json(buf: np.ndarray, offsets: np.ndarray, lengths: np.ndarray) -> list:
    """The JSON payloads at `offsets`, parsed by one json.loads."""
    raw = memoryview(buf)
    return json.loads(b"[" + b",".join([raw[o : o + n] for o, n in zip(offsets.tolist(), lengths.tolist(), strict=True)]) + b"]")
