//! CDR encoding of messages as they travel over DDS: a 4-byte encapsulation header
//! (`CDR_LE`) and the little-endian CDR body. Used for the traffic tap, so that recorded
//! bytes are exactly ROS 2's serialized messages.

use byteorder::LittleEndian;
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::{Error, Result};
use crate::msg::Message;

/// The encapsulation header of little-endian plain CDR.
const CDR_LE_HEADER: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

/// Serializes a message as ROS 2 does on the wire (encapsulation header included).
pub fn encode<M: Message>(message: &M) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    encode_into(&mut bytes, message)?;
    Ok(bytes)
}

/// Serializes a message as [`encode`] does, replacing the contents of `bytes`, so that a
/// caller writing many messages reuses one buffer.
pub fn encode_into<M: Message>(bytes: &mut Vec<u8>, message: &M) -> Result<()> {
    bytes.clear();
    bytes.extend_from_slice(&CDR_LE_HEADER);
    // The serializer counts alignment from its own start, the body's first byte.
    ros2_client::dds::rustdds::cdr_encoding::to_writer::<M, LittleEndian, _>(&mut *bytes, message)
        .map_err(|e| Error::Encoding {
            type_name: M::TYPE_NAME,
            detail: e.to_string(),
        })
}

/// Converts a value into another type with the same CDR layout by encoding and decoding it:
/// how the DDS transport hands ros2-client's own action types to this crate's and back.
pub(crate) fn transcode<A: Serialize, B: DeserializeOwned>(value: &A) -> Result<B> {
    let error = |detail: String| Error::Encoding {
        type_name: std::any::type_name::<B>(),
        detail,
    };
    let mut body = Vec::new();
    ros2_client::dds::rustdds::cdr_encoding::to_writer::<A, LittleEndian, _>(&mut body, value)
        .map_err(|e| error(e.to_string()))?;
    let (decoded, _) =
        ros2_client::dds::rustdds::cdr_encoding::from_bytes::<B, LittleEndian>(&body)
            .map_err(|e| error(e.to_string()))?;
    Ok(decoded)
}

/// Deserializes a message serialized by [`encode`] (little-endian CDR only). The bytes must
/// hold one whole message: at most 3 bytes may follow it (the padding to a multiple of 4
/// that ROS 2 adds), so a message of another type is an error rather than a misread.
pub fn decode<M: Message>(bytes: &[u8]) -> Result<M> {
    let error = |detail: String| Error::Encoding {
        type_name: M::TYPE_NAME,
        detail,
    };
    let body = match bytes {
        [0x00, 0x01, _, _, body @ ..] => body,
        _ => {
            return Err(error(
                "not little-endian CDR (bad encapsulation header)".into(),
            ));
        }
    };
    let (message, used) =
        ros2_client::dds::rustdds::cdr_encoding::from_bytes::<M, LittleEndian>(body)
            .map_err(|e| error(e.to_string()))?;
    match body.len() - used {
        0..=3 => Ok(message),
        extra => Err(error(format!("{extra} bytes after the message"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msg::builtin_interfaces::Time;
    use crate::msg::geometry_msgs::{Point, Pose, PoseStamped};
    use crate::msg::sensor_msgs::LaserScan;
    use crate::msg::std_msgs::{Header, String as RosString};

    #[test]
    fn a_string_encodes_as_ros2_does() {
        let bytes = encode(&RosString { data: "hi".into() }).unwrap();
        // header, u32 length 3 (with the NUL), 'h' 'i' NUL
        assert_eq!(bytes, [0, 1, 0, 0, 3, 0, 0, 0, b'h', b'i', 0]);
    }

    #[test]
    fn a_scan_round_trips() {
        let scan = LaserScan {
            angle_min: -1.5,
            angle_max: 1.5,
            ranges: vec![1.0, 2.5, f32::INFINITY],
            ..LaserScan::default()
        };
        let decoded: LaserScan = decode(&encode(&scan).unwrap()).unwrap();
        assert_eq!(decoded, scan);
        assert!(decode::<LaserScan>(&[1, 2]).is_err());
        // A scan is not a string with 40 bytes to spare.
        let e = decode::<RosString>(&encode(&scan).unwrap()).unwrap_err();
        assert!(e.to_string().contains("bytes after the message"), "{e}");
    }

    #[test]
    fn encoding_into_a_used_buffer_aligns_from_the_body() {
        let mut buffer = encode(&RosString {
            data: "a longer message than the next".into(),
        })
        .unwrap();
        let pose = PoseStamped {
            header: Header {
                stamp: Time { sec: 1, nanosec: 2 },
                frame_id: "a".into(),
            },
            pose: Pose {
                position: Point {
                    x: 0.5,
                    ..Point::default()
                },
                ..Pose::default()
            },
        };
        encode_into(&mut buffer, &pose).unwrap();
        // Body: stamp (8), frame id length (4), "a\0" (2), 2 bytes padding to the first f64
        // at body offset 16, then seven f64. Aligning from the buffer's start would differ.
        assert_eq!(buffer.len(), 4 + 16 + 7 * 8);
        assert_eq!(buffer[20..28], 0.5f64.to_le_bytes());
        assert_eq!(decode::<PoseStamped>(&buffer).unwrap(), pose);
    }
}
