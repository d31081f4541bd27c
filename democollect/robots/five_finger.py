"""A real five-finger hand (Inspire RH56, Modbus RTU over RS-485) behind the Hand protocol.

The hand: the Inspire Robots RH56 series (RH56DFX/BFX ...), six actuators driving twelve
joints. Over its RS-485 port (default 115200 baud, 8N1, slave id 1) it speaks standard
Modbus RTU: function 0x03 reads holding registers, 0x10 writes several, each frame ends
with the Modbus CRC-16 (poly 0xA001 reflected, init 0xFFFF, low byte first); register
values are 16-bit big-endian. The registers used here, from the RH56 user manual:

    1004  CLEAR_ERROR   write 1 to clear actuator errors
    1486  ANGLE_SET     6 goals, 0 (closed) .. 1000 (open); 0xFFFF (-1) = leave as is
    1498  FORCE_SET     6 force limits, 0 .. 1000
    1522  SPEED_SET     6 speeds, 0 .. 1000
    1546  ANGLE_ACT     6 measured angles, same scale as ANGLE_SET

Actuator order: little, ring, middle, index, thumb bend, thumb rotation. Our bends run
the other way (0 open .. 1 closed) and in the link's order (thumb, index, middle, ring,
little); the thumb rotation (opposition) is not a bend, so it is a fixed setting.

Also here, sim-free: `bends_to_joint_targets` (bends -> the hand's URDF joint angles),
`gripper_from_bends` (drive a parallel gripper from an operator's finger bends) and
`HandGripper` (let a five-finger hand stand where a parallel gripper is expected).
pyserial is imported only when a real port is opened (`open_inspire_hand`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Protocol

import numpy as np

from democollect.robots.base import Hand
from democollect.robots.errors import BackendUnavailable, HardwareError

# Same names and order as democollect.link.messages.FINGER_NAMES (robots/ does not import link/).
FINGER_NAMES: tuple[str, ...] = ("thumb", "index", "middle", "ring", "little")

# --- Modbus RTU framing --------------------------------------------------------------

READ_HOLDING_REGISTERS = 0x03
WRITE_MULTIPLE_REGISTERS = 0x10
MODBUS_EXCEPTIONS = {
    1: "illegal function",
    2: "illegal data address",
    3: "illegal data value",
    4: "slave device failure",
    5: "acknowledge",
    6: "slave device busy",
}


def crc16_modbus(data: bytes) -> int:
    """The Modbus RTU CRC-16 of `data` (sent low byte first)."""
    crc = 0xFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0xA001 if crc & 1 else crc >> 1
    return crc


def _with_crc(body: bytes) -> bytes:
    return body + crc16_modbus(body).to_bytes(2, "little")


def _check_register_args(slave: int, address: int, count: int) -> None:
    if not 1 <= slave <= 247:
        raise ValueError(f"Modbus slave id must be 1..247, got {slave}")
    if not 0 <= address <= 0xFFFF:
        raise ValueError(f"register address must be 0..65535, got {address}")
    if not 1 <= count <= 123:
        raise ValueError(f"register count must be 1..123, got {count}")


def read_request(slave: int, address: int, count: int) -> bytes:
    """The frame asking `slave` for `count` holding registers from `address` (function 0x03)."""
    _check_register_args(slave, address, count)
    return _with_crc(bytes([slave, READ_HOLDING_REGISTERS]) + address.to_bytes(2, "big") + count.to_bytes(2, "big"))


def write_request(slave: int, address: int, values: list[int]) -> bytes:
    """The frame writing 16-bit `values` to consecutive registers from `address` (function 0x10)."""
    _check_register_args(slave, address, len(values))
    for v in values:
        if not 0 <= v <= 0xFFFF:
            raise ValueError(f"register value must be 0..65535, got {v}")
    head = bytes([slave, WRITE_MULTIPLE_REGISTERS]) + address.to_bytes(2, "big") + len(values).to_bytes(2, "big")
    data = b"".join(v.to_bytes(2, "big") for v in values)
    return _with_crc(head + bytes([len(data)]) + data)


class SerialPort(Protocol):
    """What the client needs of a serial port (pyserial's `serial.Serial` has it)."""

    def write(self, data: bytes) -> int | None: ...

    def read(self, size: int) -> bytes: ...

    def reset_input_buffer(self) -> None: ...

    def close(self) -> None: ...


class ModbusRtuClient:
    """A Modbus RTU master on one serial line, talking to one slave."""

    def __init__(self, port: SerialPort, slave_id: int = 1) -> None:
        _check_register_args(slave_id, 0, 1)
        self.port = port
        self.slave_id = int(slave_id)

    def read_holding_registers(self, address: int, count: int) -> list[int]:
        """Read `count` 16-bit registers from `address`; raises HardwareError on a bad reply."""
        frame = self._transact(read_request(self.slave_id, address, count), READ_HOLDING_REGISTERS, address)
        if frame[2] != 2 * count:
            raise HardwareError(f"Modbus read of {count} registers at {address} returned {frame[2]} bytes")
        data = frame[3:-2]
        return [int.from_bytes(data[i : i + 2], "big") for i in range(0, len(data), 2)]

    def write_registers(self, address: int, values: list[int]) -> None:
        """Write 16-bit `values` from `address`; raises HardwareError unless the slave echoes the write."""
        frame = self._transact(write_request(self.slave_id, address, values), WRITE_MULTIPLE_REGISTERS, address)
        echo_addr = int.from_bytes(frame[2:4], "big")
        echo_count = int.from_bytes(frame[4:6], "big")
        if (echo_addr, echo_count) != (address, len(values)):
            raise HardwareError(
                f"Modbus write echo mismatch: wrote {len(values)} registers at {address}, "
                f"slave acknowledged {echo_count} at {echo_addr}"
            )

    def _transact(self, request: bytes, function: int, address: int) -> bytes:
        self.port.reset_input_buffer()  # a late reply to an earlier request must not be read as this one's
        self.port.write(request)
        head = self._read(2, function, address)
        if head[0] != self.slave_id:
            raise HardwareError(f"Modbus reply from slave {head[0]}, expected {self.slave_id}")
        if head[1] == function | 0x80:
            frame = head + self._read(3, function, address)
            self._check_crc(frame)
            code = frame[2]
            raise HardwareError(
                f"hand refused Modbus function {function:#04x} at register {address}: "
                f"exception {code} ({MODBUS_EXCEPTIONS.get(code, 'unknown')})"
            )
        if head[1] != function:
            raise HardwareError(f"Modbus reply has function {head[1]:#04x}, expected {function:#04x}")
        if function == READ_HOLDING_REGISTERS:
            count = self._read(1, function, address)
            frame = head + count + self._read(count[0] + 2, function, address)
        else:
            frame = head + self._read(6, function, address)
        self._check_crc(frame)
        return frame

    def _read(self, n: int, function: int, address: int) -> bytes:
        data = self.port.read(n)
        if len(data) < n:
            raise HardwareError(
                f"no complete Modbus reply to function {function:#04x} at register {address} "
                f"(got {len(data)} of {n} bytes before the timeout): is the hand powered and on this port?"
            )
        return bytes(data)

    @staticmethod
    def _check_crc(frame: bytes) -> None:
        if crc16_modbus(frame[:-2]) != int.from_bytes(frame[-2:], "little"):
            raise HardwareError(f"Modbus reply failed its CRC check: {frame.hex(' ')}")


# --- the RH56's registers and the bend <-> actuator mapping -------------------------

REG_CLEAR_ERROR = 1004
REG_ANGLE_SET = 1486
REG_FORCE_SET = 1498
REG_SPEED_SET = 1522
REG_ANGLE_ACT = 1546
RH56_ACTUATORS: tuple[str, ...] = ("little", "ring", "middle", "index", "thumb_bend", "thumb_rotation")
RH56_OPEN = 1000  # register value of a fully open (straight) actuator; 0 is fully closed
# For each RH56 actuator 0..4, which bend (FINGER_NAMES index) drives it.
_BEND_OF_ACTUATOR = (4, 3, 2, 1, 0)


def _clean_bends(bends: np.ndarray) -> np.ndarray:
    b = np.asarray(bends, dtype=float)
    if b.shape != (5,):
        raise ValueError(f"finger bends must have shape (5,) ({', '.join(FINGER_NAMES)}), got {b.shape}")
    if not np.all(np.isfinite(b)):
        raise ValueError(f"finger bends are not finite: {b}")
    return np.clip(b, 0.0, 1.0)


def _check_fraction(name: str, value: float) -> float:
    value = float(value)
    if not (math.isfinite(value) and 0.0 <= value <= 1.0):
        raise ValueError(f"{name} must be within 0..1, got {value}")
    return value


def bends_to_rh56_angles(bends: np.ndarray, thumb_rotation: float = 0.5) -> list[int]:
    """The six ANGLE_SET register values for bends (thumb..little, 0 open..1 closed).

    `thumb_rotation` is the thumb's opposition, 0 (beside the palm, register 1000) .. 1
    (fully across it, register 0).
    """
    b = _clean_bends(bends)
    rot = _check_fraction("thumb_rotation", thumb_rotation)
    closure = [b[i] for i in _BEND_OF_ACTUATOR] + [rot]
    return [int(round(RH56_OPEN * (1.0 - c))) for c in closure]


def rh56_angles_to_bends(angles: list[int]) -> np.ndarray:
    """Bends (thumb..little) from six ANGLE_ACT register values (the thumb rotation is dropped)."""
    if len(angles) != 6:
        raise ValueError(f"the RH56 reports 6 actuator angles, got {len(angles)}")
    a = np.clip(np.asarray(angles[:5], dtype=float), 0.0, RH56_OPEN)  # 0xFFFF etc. read as the nearest end
    bends = np.empty(5)
    for actuator, finger in enumerate(_BEND_OF_ACTUATOR):
        bends[finger] = 1.0 - a[actuator] / RH56_OPEN
    return bends


def _register_scale(name: str, value: int | None) -> list[int] | None:
    if value is None:
        return None
    if not 0 <= int(value) <= 1000:
        raise ValueError(f"{name} must be within 0..1000 (the RH56's register scale), got {value}")
    return [int(value)] * 6


class InspireHand:
    """An Inspire RH56 hand on a Modbus RTU line (implements robots.base.Hand).

    A single failed exchange (garbled reply, timeout) is counted in `comm_errors` and
    dropped: the goal is sent again with the next call, and reads return the last good
    bends. After `max_consecutive_errors` failures in a row the hand is taken as gone and
    HardwareError is raised.
    """

    def __init__(
        self,
        client: ModbusRtuClient,
        thumb_rotation: float = 0.5,
        speed: int | None = None,
        force: int | None = None,
        max_consecutive_errors: int = 10,
    ) -> None:
        self.client = client
        self.thumb_rotation = _check_fraction("hand_thumb_rotation", thumb_rotation)
        if max_consecutive_errors < 1:
            raise ValueError("max_consecutive_errors must be >= 1")
        self.max_consecutive_errors = int(max_consecutive_errors)
        self.comm_errors = 0
        self._consecutive = 0
        self._sent: list[int] | None = None
        self._bends = np.zeros(5)
        speeds, forces = _register_scale("hand_speed", speed), _register_scale("hand_force", force)
        # Start-up exchanges are not forgiven: a hand that cannot be set up should say so now.
        client.write_registers(REG_CLEAR_ERROR, [1])
        if speeds is not None:
            client.write_registers(REG_SPEED_SET, speeds)
        if forces is not None:
            client.write_registers(REG_FORCE_SET, forces)
        self._bends = rh56_angles_to_bends(client.read_holding_registers(REG_ANGLE_ACT, 6))

    def set_finger_bends(self, bends: np.ndarray) -> None:
        """Goal bends (5,), thumb..little, 0 open .. 1 closed; clipped to 0..1, NaN refused."""
        values = bends_to_rh56_angles(bends, self.thumb_rotation)
        if values == self._sent:
            return  # the hand already has this goal
        if self._exchange(lambda: self.client.write_registers(REG_ANGLE_SET, values)):
            self._sent = values

    def get_finger_bends(self) -> np.ndarray:
        """Measured bends (5,), thumb..little (the last good reading if this exchange failed)."""
        angles = self._exchange(lambda: self.client.read_holding_registers(REG_ANGLE_ACT, 6))
        if angles is not None:
            self._bends = rh56_angles_to_bends(angles)
        return self._bends.copy()

    def close(self) -> None:
        """Close the serial port (the fingers stay where they are)."""
        self.client.port.close()

    def _exchange(self, op) -> Any:
        try:
            result = op()
        except HardwareError as err:
            self.comm_errors += 1
            self._consecutive += 1
            if self._consecutive >= self.max_consecutive_errors:
                raise HardwareError(f"five-finger hand: {self._consecutive} failed exchanges in a row; last: {err}") from err
            return None
        self._consecutive = 0
        return True if result is None else result


# --- opening a real hand from the recipe ---------------------------------------------


@dataclass(frozen=True)
class HandSettings:
    """The five-finger hand's keys in `robot.settings` (see docs/hardware.md)."""

    port: str = "/dev/ttyUSB0"
    baudrate: int = 115200
    slave_id: int = 1
    timeout_s: float = 0.05
    speed: int | None = None
    force: int | None = None
    thumb_rotation: float = 0.5

    @classmethod
    def from_settings(cls, settings: Mapping[str, Any]) -> "HandSettings":
        """Read the `hand_*` keys (others are ignored); a wrong type names the key."""
        def get(key: str, kind: type, default: Any) -> Any:
            if key not in settings:
                return default
            v = settings[key]
            if kind is float and isinstance(v, int) and not isinstance(v, bool):
                v = float(v)
            if not isinstance(v, kind) or isinstance(v, bool):
                raise ValueError(f"robot.settings.{key} must be of type {kind.__name__}, got {v!r}")
            return v

        s = cls(
            port=get("hand_port", str, cls.port),
            baudrate=get("hand_baudrate", int, cls.baudrate),
            slave_id=get("hand_slave_id", int, cls.slave_id),
            timeout_s=get("hand_timeout_s", float, cls.timeout_s),
            speed=get("hand_speed", int, None),
            force=get("hand_force", int, None),
            thumb_rotation=get("hand_thumb_rotation", float, cls.thumb_rotation),
        )
        if s.baudrate <= 0 or not (math.isfinite(s.timeout_s) and s.timeout_s > 0):
            raise ValueError("robot.settings.hand_baudrate and hand_timeout_s must be > 0")
        return s


HAND_SETTING_KEYS = frozenset(
    {"hand_port", "hand_baudrate", "hand_slave_id", "hand_timeout_s", "hand_speed", "hand_force", "hand_thumb_rotation"}
)


def open_inspire_hand(settings: HandSettings, port: SerialPort | None = None) -> InspireHand:
    """Connect to an RH56 hand: on `port` if given (any object with pyserial's methods), else
    by opening `settings.port` with pyserial (raises BackendUnavailable if pyserial is missing)."""
    if port is None:
        try:
            import serial  # lazy: only a real hand needs pyserial
        except ImportError as err:
            raise BackendUnavailable(
                "the five-finger hand needs pyserial (pip install pyserial): see docs/hardware.md"
            ) from err
        try:
            port = serial.Serial(
                port=settings.port, baudrate=settings.baudrate, bytesize=serial.EIGHTBITS,
                parity=serial.PARITY_NONE, stopbits=serial.STOPBITS_ONE, timeout=settings.timeout_s,
            )
        except (serial.SerialException, OSError) as err:
            raise HardwareError(f"cannot open the hand's serial port {settings.port!r}: {err}") from err
    return InspireHand(
        ModbusRtuClient(port, settings.slave_id),
        thumb_rotation=settings.thumb_rotation, speed=settings.speed, force=settings.force,
    )


def make_five_finger_hand(settings: Any, port: SerialPort | None = None) -> InspireHand:
    """The hand a recipe's `robot.settings` describes (`hand_port`, `hand_baudrate` ...).

    `settings` is a mapping or a backend's typed settings (robots.settings_five_finger.FiveFingerOptions).
    """
    if hasattr(settings, "model_dump"):  # typed settings: unset keys (None) take HandSettings' defaults
        settings = settings.model_dump(exclude_none=True)
    return open_inspire_hand(HandSettings.from_settings(settings), port)


# --- sim-free mappings ---------------------------------------------------------------

# The RH56's joints as its URDF has them (dexsuite/dex-urdf, inspire_hand_right.urdf):
# one driven joint per finger with an intermediate joint mimicking it, and a thumb with a
# yaw (opposition) joint plus a pitch (bend) joint driving two more.
_FINGER_JOINTS = {"index": "index", "middle": "middle", "ring": "ring", "little": "pinky"}
_PROXIMAL_UPPER = 1.47  # rad
_INTERMEDIATE_MIMIC = (1.06399, -0.04545, -0.04545, 1.56)  # multiplier, offset, lower, upper
_THUMB_YAW_UPPER = 1.308
_THUMB_PITCH_UPPER = 0.6
_THUMB_MIMIC = {"thumb_intermediate_joint": (1.334, 0.8), "thumb_distal_joint": (0.667, 0.4)}  # multiplier, upper


def bends_to_joint_targets(bends: np.ndarray, thumb_rotation: float = 0.5) -> dict[str, float]:
    """Joint angles (rad) of the RH56's URDF for finger bends (thumb..little, 0 open .. 1 closed).

    Each bend scales its finger's driven joint over its range; the coupled joints follow
    with the URDF's mimic multipliers; `thumb_rotation` (0..1) sets the thumb's yaw.
    """
    b = _clean_bends(bends)
    rot = _check_fraction("thumb_rotation", thumb_rotation)
    targets: dict[str, float] = {"thumb_proximal_yaw_joint": rot * _THUMB_YAW_UPPER}
    pitch = float(b[0]) * _THUMB_PITCH_UPPER
    targets["thumb_proximal_pitch_joint"] = pitch
    for joint, (mult, upper) in _THUMB_MIMIC.items():
        targets[joint] = min(mult * pitch, upper)
    mult, offset, lower, upper = _INTERMEDIATE_MIMIC
    for i, finger in enumerate(FINGER_NAMES[1:], start=1):
        urdf = _FINGER_JOINTS[finger]
        proximal = float(b[i]) * _PROXIMAL_UPPER
        targets[f"{urdf}_proximal_joint"] = proximal
        targets[f"{urdf}_intermediate_joint"] = min(max(mult * proximal + offset, lower), upper)
    return targets


def gripper_from_bends(bends: np.ndarray, max_width: float) -> float:
    """A parallel gripper's width (m) from finger bends: the thumb-index pinch closes it.

    width = max_width * (1 - mean(thumb, index)); all bends 0 -> fully open, thumb and
    index fully bent -> closed.
    """
    b = _clean_bends(bends)
    max_width = float(max_width)
    if not (math.isfinite(max_width) and max_width > 0):
        raise ValueError(f"max_width must be > 0, got {max_width}")
    closure = 0.5 * (b[0] + b[1])
    return float(min(max(max_width * (1.0 - closure), 0.0), max_width))


class HandGripper:
    """A five-finger hand driven as a parallel gripper (implements robots.base.Gripper).

    goto_gripper(w) bends every finger by 1 - w / max_width; the width read back is
    `gripper_from_bends` of the measured bends, so the two agree for a uniform grasp.
    """

    def __init__(self, hand: Hand, max_width: float) -> None:
        if not (math.isfinite(max_width) and max_width > 0):
            raise ValueError(f"max_width must be > 0, got {max_width}")
        self.hand = hand
        self.max_width = float(max_width)

    def goto_gripper(self, width: float) -> None:
        """Goal opening (m), clipped to 0..max_width; NaN refused."""
        width = float(width)
        if not math.isfinite(width):
            raise ValueError(f"gripper width is not finite: {width}")
        width = min(max(width, 0.0), self.max_width)
        self.hand.set_finger_bends(np.full(5, 1.0 - width / self.max_width))

    def get_gripper_width(self) -> float:
        """Opening (m) equivalent to the hand's measured bends."""
        return gripper_from_bends(self.hand.get_finger_bends(), self.max_width)
