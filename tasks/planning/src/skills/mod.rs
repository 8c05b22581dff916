//! Skills: path following, laser-scan processing, avoidance, wander, approach and target
//! tracking.
