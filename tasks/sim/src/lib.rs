//! The one simulated robot that all task implementations run on: worlds, a differential-drive
//! robot, laser, camera, moving obstacles and target, fault injection, recording and plots.
#![deny(missing_docs)]
