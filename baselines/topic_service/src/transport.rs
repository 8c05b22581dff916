//! The choice of transport behind the API: deterministic in-process delivery, or ROS 2 over
//! DDS (RustDDS through ros2-client), loopback-only unless explicitly opened up.

use std::net::{IpAddr, Ipv4Addr};

/// Which network interfaces a DDS participant may use.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Networks {
    /// Only the loopback interface, `127.0.0.1`: nothing leaves the machine. The default.
    #[default]
    LoopbackOnly,
    /// Exactly these interface addresses. An explicit opt-in for running nodes on several
    /// machines; no default and no test uses it.
    Only(Vec<IpAddr>),
}

impl Networks {
    /// The interface addresses to give RustDDS.
    pub(crate) fn addresses(&self) -> Vec<IpAddr> {
        match self {
            Networks::LoopbackOnly => vec![IpAddr::V4(Ipv4Addr::LOCALHOST)],
            Networks::Only(addresses) => addresses.clone(),
        }
    }
}

/// Settings of the DDS transport.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct DdsOptions {
    /// The DDS domain id (`ROS_DOMAIN_ID`), 0-232.
    pub domain_id: u16,
    /// Which interfaces participants use.
    pub networks: Networks,
}

impl DdsOptions {
    /// Loopback-only DDS on `domain_id`.
    pub fn loopback(domain_id: u16) -> DdsOptions {
        DdsOptions {
            domain_id,
            networks: Networks::LoopbackOnly,
        }
    }
}

/// How the nodes of an executor talk to each other and to the outside.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Transport {
    /// In-process, deterministic, single-threaded: messages are queued in memory and
    /// callbacks run in a defined order (see [`Executor`](crate::Executor)). Only the nodes of
    /// one executor see each other. The default.
    #[default]
    InProcess,
    /// Real ROS 2 over DDS: every node gets its own participant (ros2-client `Context`), so
    /// nodes in other executors, threads, processes, or other ROS 2 implementations on the
    /// same domain see its topics (`rt/...`, CDR).
    Dds(DdsOptions),
}
