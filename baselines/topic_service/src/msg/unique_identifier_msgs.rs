//! `unique_identifier_msgs`: the UUID that names an action goal.

use serde::{Deserialize, Serialize};

use crate::impl_message;

/// `unique_identifier_msgs/msg/UUID`: 16 bytes (`uint8[16] uuid`), a goal's id.
#[derive(Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct UUID {
    /// The bytes.
    pub uuid: [u8; 16],
}

impl UUID {
    /// The all-zero id, which in a cancel request means "any goal".
    pub const ZERO: UUID = UUID { uuid: [0; 16] };

    /// Whether this is the all-zero id.
    pub fn is_zero(&self) -> bool {
        *self == UUID::ZERO
    }
}

impl std::fmt::Debug for UUID {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self, f)
    }
}

impl std::fmt::Display for UUID {
    /// The usual 8-4-4-4-12 hexadecimal form.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, byte) in self.uuid.iter().enumerate() {
            if matches!(i, 4 | 6 | 8 | 10) {
                f.write_str("-")?;
            }
            write!(f, "{byte:02x}")?;
        }
        Ok(())
    }
}

impl_message!(UUID => "unique_identifier_msgs/msg/UUID");
