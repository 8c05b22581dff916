//! POMDP planning: problem interfaces, the `.pomdp` format, an offline point-based solver
//! with policy-graph extraction and an online planner.
