"""The Inspire RH56 hand over Modbus RTU, against a fake serial port that is the hand.

The fake speaks the device side of Modbus RTU as the RH56 does: it checks each request's
CRC with its own (table-driven) CRC-16, stays silent on a bad CRC or another slave id,
answers reads (0x03) and multi-register writes (0x10) with correctly framed replies, and
exception replies for unknown registers; its fingers move toward ANGLE_SET when stepped.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest

from democollect.robots.base import Gripper, Hand
from democollect.robots.errors import BackendUnavailable, HardwareError
from democollect.robots.five_finger import (
    HandGripper,
    InspireHand,
    ModbusRtuClient,
    bends_to_joint_targets,
    crc16_modbus,
    gripper_from_bends,
    make_five_finger_hand,
    open_inspire_hand,
    HandSettings,
    read_request,
    write_request,
)


def _crc_table() -> list[int]:
    table = []
    for i in range(256):
        c = i
        for _ in range(8):
            c = (c >> 1) ^ 0xA001 if c & 1 else c >> 1
        table.append(c)
    return table


_TABLE = _crc_table()


def device_crc(data: bytes) -> bytes:
    """The device's CRC-16/MODBUS, table-driven (independent of the client's bitwise one)."""
    crc = 0xFFFF
    for b in data:
        crc = (crc >> 8) ^ _TABLE[(crc ^ b) & 0xFF]
    return bytes([crc & 0xFF, crc >> 8])


# Register blocks of the RH56 (start, length) the fake serves.
BLOCKS = {"CLEAR_ERROR": (1004, 1), "ANGLE_SET": (1486, 6), "FORCE_SET": (1498, 6), "SPEED_SET": (1522, 6),
          "ANGLE_ACT": (1546, 6)}


class FakeRH56Port:
    """A pyserial-like port with an RH56 (Modbus RTU slave) on the other end."""

    def __init__(self, slave_id: int = 1, angles: list[int] | None = None) -> None:
        self.slave_id = slave_id
        self.regs: dict[int, int] = {}
        for start, n in BLOCKS.values():
            for a in range(start, start + n):
                self.regs[a] = 0
        for i, v in enumerate(angles or [1000] * 6):
            self.regs[1486 + i] = self.regs[1546 + i] = v
        self.out = bytearray()
        self.requests: list[bytes] = []
        self.bad_crc = 0
        self.silent = False  # unplugged
        self.corrupt_next = False  # flip a bit in the next reply
        self.busy = False  # answer every request with exception 6
        self.closed = False

    # --- pyserial's interface ---
    def write(self, data: bytes) -> int:
        data = bytes(data)
        self.requests.append(data)
        if self.silent:
            return len(data)
        if len(data) < 4 or device_crc(data[:-2]) != data[-2:]:
            self.bad_crc += 1  # a Modbus slave ignores a frame with a bad CRC
            return len(data)
        if data[0] != self.slave_id:
            return len(data)
        reply = self._serve(data[1], data[2:-2])
        if self.corrupt_next:
            reply = bytearray(reply)
            reply[3] ^= 0x40
            self.corrupt_next = False
        self.out += reply
        return len(data)

    def read(self, size: int) -> bytes:
        chunk = bytes(self.out[:size])
        del self.out[:size]
        return chunk  # fewer bytes than asked = the timeout passed

    def reset_input_buffer(self) -> None:
        self.out.clear()

    def close(self) -> None:
        self.closed = True

    # --- the device ---
    def _frame(self, body: bytes) -> bytes:
        return bytes([self.slave_id]) + body + device_crc(bytes([self.slave_id]) + body)

    def _exception(self, function: int, code: int) -> bytes:
        return self._frame(bytes([function | 0x80, code]))

    def _serve(self, function: int, pdu: bytes) -> bytes:
        if self.busy:
            return self._exception(function, 6)
        if function == 0x03:
            addr, count = int.from_bytes(pdu[0:2], "big"), int.from_bytes(pdu[2:4], "big")
            if any(a not in self.regs for a in range(addr, addr + count)):
                return self._exception(function, 2)
            data = b"".join(self.regs[a].to_bytes(2, "big") for a in range(addr, addr + count))
            return self._frame(bytes([0x03, len(data)]) + data)
        if function == 0x10:
            addr, count, nbytes = int.from_bytes(pdu[0:2], "big"), int.from_bytes(pdu[2:4], "big"), pdu[4]
            values = pdu[5:]
            if nbytes != 2 * count or len(values) != nbytes:
                return self._exception(function, 3)
            if any(a not in self.regs for a in range(addr, addr + count)) or addr == 1546:  # ANGLE_ACT is read-only
                return self._exception(function, 2)
            for i in range(count):
                self.regs[addr + i] = int.from_bytes(values[2 * i : 2 * i + 2], "big")
            return self._frame(bytes([0x10]) + pdu[0:4])
        return self._exception(function, 1)

    def step(self, units: int = 1000) -> None:
        """Let the actuators move up to `units` toward their goals (0xFFFF = no goal)."""
        for i in range(6):
            goal, act = self.regs[1486 + i], self.regs[1546 + i]
            if goal == 0xFFFF:
                continue
            self.regs[1546 + i] = act + int(np.clip(goal - act, -units, units))

    def block(self, name: str) -> list[int]:
        start, n = BLOCKS[name]
        return [self.regs[a] for a in range(start, start + n)]


@pytest.fixture
def port() -> FakeRH56Port:
    return FakeRH56Port()


def test_crc_known_vector() -> None:
    # The textbook Modbus example: read 10 registers from 0 on slave 1 -> CRC bytes C5 CD.
    assert crc16_modbus(bytes.fromhex("01 03 00 00 00 0A")).to_bytes(2, "little") == bytes.fromhex("C5 CD")
    body = bytes(range(40))
    assert crc16_modbus(body).to_bytes(2, "little") == device_crc(body)


def test_request_frames() -> None:
    req = read_request(1, 1546, 6)
    assert req[:-2] == bytes.fromhex("01 03 06 0A 00 06") and req[-2:] == device_crc(req[:-2])
    req = write_request(1, 1486, [1000, 0, 500, 1, 65535, 256])
    assert req[:7] == bytes.fromhex("01 10 05 CE 00 06 0C")
    assert req[7:-2] == bytes.fromhex("03 E8 00 00 01 F4 00 01 FF FF 01 00")
    assert req[-2:] == device_crc(req[:-2])
    with pytest.raises(ValueError):
        write_request(1, 1486, [70000])
    with pytest.raises(ValueError):
        read_request(0, 1546, 6)


def test_startup_clears_errors_and_sets_speed_force(port: FakeRH56Port) -> None:
    InspireHand(ModbusRtuClient(port), speed=700, force=300)
    assert port.regs[1004] == 1
    assert port.block("SPEED_SET") == [700] * 6 and port.block("FORCE_SET") == [300] * 6
    assert port.bad_crc == 0


def test_bends_reach_the_registers_in_rh56_order(port: FakeRH56Port) -> None:
    hand = InspireHand(ModbusRtuClient(port), thumb_rotation=0.25)
    assert isinstance(hand, Hand)
    hand.set_finger_bends(np.array([0.1, 0.2, 0.3, 0.4, 0.5]))  # thumb, index, middle, ring, little
    # little, ring, middle, index, thumb bend, thumb rotation; 1000 = open
    assert port.block("ANGLE_SET") == [500, 600, 700, 800, 900, 750]
    assert port.bad_crc == 0


def test_bends_round_trip_through_the_moving_hand(port: FakeRH56Port) -> None:
    hand = InspireHand(ModbusRtuClient(port))
    goal = np.array([0.9, 0.05, 0.5, 0.333, 1.0])
    hand.set_finger_bends(goal)
    assert np.allclose(hand.get_finger_bends(), 0.0)  # measured, not commanded: not moved yet
    port.step(100)
    partway = hand.get_finger_bends()
    assert np.all(partway <= goal + 1e-9) and np.any(partway > 0)
    port.step()
    assert np.allclose(hand.get_finger_bends(), goal, atol=0.5e-3)  # the register scale is 1/1000


def test_bends_clipped_and_nan_refused(port: FakeRH56Port) -> None:
    hand = InspireHand(ModbusRtuClient(port))
    hand.set_finger_bends(np.array([1.5, -0.2, 0.0, 1.0, 2.0]))
    assert port.block("ANGLE_SET")[:5] == [0, 0, 1000, 1000, 0]
    n = len(port.requests)
    with pytest.raises(ValueError, match="not finite"):
        hand.set_finger_bends(np.array([0.1, np.nan, 0.1, 0.1, 0.1]))
    with pytest.raises(ValueError, match="shape"):
        hand.set_finger_bends(np.zeros(6))
    assert len(port.requests) == n


def test_same_goal_not_resent(port: FakeRH56Port) -> None:
    hand = InspireHand(ModbusRtuClient(port))
    hand.set_finger_bends(np.full(5, 0.3))
    n = len(port.requests)
    hand.set_finger_bends(np.full(5, 0.3))
    hand.set_finger_bends(np.full(5, 0.3002))  # rounds to the same registers
    assert len(port.requests) == n
    hand.set_finger_bends(np.full(5, 0.4))
    assert len(port.requests) == n + 1


def test_stale_bytes_are_not_taken_for_the_reply(port: FakeRH56Port) -> None:
    client = ModbusRtuClient(port)
    port.out += b"\x01\x03\x0c" + b"\x00" * 14  # a late reply to some earlier request
    assert client.read_holding_registers(1546, 6) == [1000] * 6


def test_exception_reply_is_a_clear_error(port: FakeRH56Port) -> None:
    client = ModbusRtuClient(port)
    with pytest.raises(HardwareError, match="exception 2 \\(illegal data address\\)"):
        client.read_holding_registers(3, 2)
    with pytest.raises(HardwareError, match="exception 2"):
        client.write_registers(1546, [0] * 6)


def test_corrupt_reply_fails_its_crc(port: FakeRH56Port) -> None:
    client = ModbusRtuClient(port)
    port.corrupt_next = True
    with pytest.raises(HardwareError, match="CRC"):
        client.read_holding_registers(1546, 6)


def test_no_reply_is_a_clear_error(port: FakeRH56Port) -> None:
    client = ModbusRtuClient(port)
    port.silent = True
    with pytest.raises(HardwareError, match="no complete Modbus reply"):
        client.write_registers(1486, [500] * 6)


def test_wrong_slave_id_gets_no_answer() -> None:
    port = FakeRH56Port(slave_id=2)
    with pytest.raises(HardwareError, match="no complete"):
        ModbusRtuClient(port, slave_id=1).read_holding_registers(1546, 6)
    assert ModbusRtuClient(port, slave_id=2).read_holding_registers(1546, 6) == [1000] * 6


def test_glitches_are_counted_then_a_dead_hand_raises(port: FakeRH56Port) -> None:
    hand = InspireHand(ModbusRtuClient(port), max_consecutive_errors=3)
    hand.set_finger_bends(np.full(5, 0.5))
    port.step()
    good = hand.get_finger_bends()
    port.corrupt_next = True
    assert np.allclose(hand.get_finger_bends(), good)  # the last good reading
    assert hand.comm_errors == 1
    port.busy = True
    hand.set_finger_bends(np.full(5, 0.2))  # counted and dropped ...
    assert port.block("ANGLE_SET")[0] == 500
    port.busy = False
    hand.set_finger_bends(np.full(5, 0.2))  # ... and sent with the next call
    assert port.block("ANGLE_SET")[0] == 800
    port.silent = True
    hand.get_finger_bends()
    hand.get_finger_bends()
    with pytest.raises(HardwareError, match="3 failed exchanges in a row"):
        hand.get_finger_bends()


def test_joint_targets_follow_the_urdf() -> None:
    open_ = bends_to_joint_targets(np.zeros(5), thumb_rotation=0.0)
    closed = bends_to_joint_targets(np.ones(5), thumb_rotation=1.0)
    assert len(open_) == 12 and set(open_) == set(closed)
    assert open_["index_proximal_joint"] == 0.0 and closed["index_proximal_joint"] == pytest.approx(1.47)
    assert closed["pinky_intermediate_joint"] == pytest.approx(1.06399 * 1.47 - 0.04545)
    assert closed["thumb_proximal_pitch_joint"] == pytest.approx(0.6)
    assert closed["thumb_intermediate_joint"] == pytest.approx(0.8) and closed["thumb_distal_joint"] == pytest.approx(0.4)
    assert open_["thumb_proximal_yaw_joint"] == 0.0 and closed["thumb_proximal_yaw_joint"] == pytest.approx(1.308)
    limits = {"proximal_joint": (0, 1.47), "intermediate_joint": (-0.04545, 1.56)}
    rng = np.random.default_rng(0)
    for _ in range(50):
        t = bends_to_joint_targets(rng.uniform(0, 1, 5))
        for name, value in t.items():
            if not name.startswith("thumb"):
                lo, hi = limits["proximal_joint" if "proximal" in name else "intermediate_joint"]
                assert lo - 1e-12 <= value <= hi + 1e-12
    # each finger's bend drives only its own joints
    b = np.zeros(5)
    b[2] = 0.5
    t = bends_to_joint_targets(b)
    assert t["middle_proximal_joint"] == pytest.approx(0.735) and t["index_proximal_joint"] == 0.0


def test_gripper_from_bends() -> None:
    assert gripper_from_bends(np.zeros(5), 0.08) == pytest.approx(0.08)
    assert gripper_from_bends(np.array([1, 1, 0, 0, 0]), 0.08) == pytest.approx(0.0)
    assert gripper_from_bends(np.array([0.5, 0.5, 1, 1, 1]), 0.08) == pytest.approx(0.04)
    assert gripper_from_bends(np.array([2, 2, 0, 0, 0]), 0.08) == 0.0  # clipped
    with pytest.raises(ValueError):
        gripper_from_bends(np.array([np.nan, 0, 0, 0, 0]), 0.08)
    with pytest.raises(ValueError):
        gripper_from_bends(np.zeros(4), 0.08)


def test_hand_as_gripper_round_trip(port: FakeRH56Port) -> None:
    grip = HandGripper(InspireHand(ModbusRtuClient(port)), max_width=0.08)
    assert isinstance(grip, Gripper)
    grip.goto_gripper(0.03)
    port.step()
    assert grip.get_gripper_width() == pytest.approx(0.03, abs=0.08e-3)
    grip.goto_gripper(1.0)
    port.step()
    assert grip.get_gripper_width() == pytest.approx(0.08)
    with pytest.raises(ValueError):
        grip.goto_gripper(float("nan"))


def test_made_from_recipe_settings(port: FakeRH56Port) -> None:
    hand = make_five_finger_hand({"hand_slave_id": 1, "hand_speed": 900, "hand_thumb_rotation": 1.0, "ik_hz": 5}, port=port)
    assert port.block("SPEED_SET") == [900] * 6 and hand.thumb_rotation == 1.0
    hand.set_finger_bends(np.zeros(5))
    assert port.block("ANGLE_SET")[5] == 0  # thumb fully opposed
    hand.close()
    assert port.closed
    with pytest.raises(ValueError, match="hand_baudrate must be of type int"):
        HandSettings.from_settings({"hand_baudrate": "fast"})
    with pytest.raises(ValueError, match="hand_speed must be within 0..1000"):
        make_five_finger_hand({"hand_speed": 5000}, port=FakeRH56Port())


def test_made_from_typed_recipe_settings(port: FakeRH56Port) -> None:
    from democollect.robots.settings_frankapy import FrankaPyOptions

    hand = make_five_finger_hand(FrankaPyOptions(hand_speed=800, hand_thumb_rotation=0.0), port=port)
    assert port.block("SPEED_SET") == [800] * 6 and hand.thumb_rotation == 0.0


def test_missing_pyserial_gives_clear_error(monkeypatch) -> None:
    monkeypatch.setitem(sys.modules, "serial", None)
    with pytest.raises(BackendUnavailable, match="pyserial.*docs/hardware.md"):
        open_inspire_hand(HandSettings())
