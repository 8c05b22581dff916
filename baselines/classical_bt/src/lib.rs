//! A classical behavior-tree engine whose node names and semantics follow BehaviorTree.CPP v4.
#![deny(missing_docs)]
