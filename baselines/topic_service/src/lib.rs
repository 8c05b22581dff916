//! A ROS 2-style framework of nodes, topics, services, timers and parameters, with an
//! in-process transport and a DDS transport that speaks real ROS 2 on the wire.
#![deny(missing_docs)]
