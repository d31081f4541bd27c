"""The headset link: messages, the binary codec (protocol v1), fragmentation, pairing, UDP endpoints, scene sync.

Nothing here knows pybullet or the sim. The protocol itself is specified in docs/protocol.md.
"""

from democollect.link.codec import (
    HEADER_SIZE,
    VERSION,
    CodecError,
    decode_datagram,
    decode_header,
    decode_headset_frame,
    decode_payload,
    decode_station_update,
    encode_datagrams,
    encode_headset_frame,
    encode_payload,
    encode_station_update,
)
from democollect.link.endpoint import (
    HEADSET_PORT,
    STATION_PORT,
    HeadsetEndpoint,
    LinkEndpoint,
    StationEndpoint,
    new_session_id,
)
from democollect.link.fragments import MAX_FRAGMENT_PAYLOAD, Reassembler, split
from democollect.link.messages import (
    BUTTON_NAMES,
    FINGER_NAMES,
    BlockReason,
    Buttons,
    EpisodeLabel,
    EpisodeState,
    EpisodeStatus,
    GoalFeedback,
    GoalStatus,
    HeadsetFrame,
    LinkDrops,
    LinkState,
    Message,
    ObjectCreate,
    ObjectDescriptor,
    ObjectUpdate,
    StationUpdate,
)
from democollect.link.pairing import Pairing, PairingError
from democollect.link.receiver import Receiver, SequenceWindow
from democollect.link.scene_sync import HeadsetScene, SceneDelta, SceneSync
from democollect.link.stats import LinkStats

__all__ = [
    "BUTTON_NAMES", "FINGER_NAMES", "HEADER_SIZE", "HEADSET_PORT", "MAX_FRAGMENT_PAYLOAD", "STATION_PORT", "VERSION",
    "BlockReason", "Buttons", "CodecError", "EpisodeLabel", "EpisodeState", "EpisodeStatus", "GoalFeedback",
    "GoalStatus", "HeadsetEndpoint", "HeadsetFrame", "HeadsetScene", "LinkDrops", "LinkEndpoint", "LinkState",
    "LinkStats", "Message", "ObjectCreate", "ObjectDescriptor", "ObjectUpdate", "Pairing", "PairingError",
    "Reassembler", "Receiver", "SceneDelta", "SceneSync", "SequenceWindow", "StationEndpoint", "StationUpdate",
    "decode_datagram", "decode_header", "decode_headset_frame", "decode_payload", "decode_station_update",
    "encode_datagrams", "encode_headset_frame", "encode_payload", "encode_station_update", "new_session_id", "split",
]
