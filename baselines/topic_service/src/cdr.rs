//! CDR encoding of messages as they travel over DDS: a 4-byte encapsulation header
//! (`CDR_LE`) and the little-endian CDR body. Used for the traffic tap, so that recorded
//! bytes are exactly ROS 2's serialized messages.

use byteorder::LittleEndian;

use crate::error::{Error, Result};
use crate::msg::Message;

/// The encapsulation header of little-endian plain CDR.
const CDR_LE_HEADER: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

/// Serializes a message as ROS 2 does on the wire (encapsulation header included).
pub fn encode<M: Message>(message: &M) -> Result<Vec<u8>> {
    let body = ros2_client::dds::rustdds::cdr_encoding::to_vec::<M, LittleEndian>(message)
        .map_err(|e| Error::Encoding {
            type_name: M::TYPE_NAME,
            detail: e.to_string(),
        })?;
    let mut bytes = Vec::with_capacity(4 + body.len());
    bytes.extend_from_slice(&CDR_LE_HEADER);
    bytes.extend_from_slice(&body);
    Ok(bytes)
}

/// Deserializes a message serialized by [`encode`] (little-endian CDR only).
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
    ros2_client::dds::rustdds::cdr_encoding::from_bytes::<M, LittleEndian>(body)
        .map(|(message, _)| message)
        .map_err(|e| error(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msg::sensor_msgs::LaserScan;
    use crate::msg::std_msgs::String as RosString;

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
    }
}
