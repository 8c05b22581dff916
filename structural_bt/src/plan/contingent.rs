//! A contingent plan: a policy graph whose nodes hold an operator and whose edges are
//! labelled with the observations of sensing operators (offline probabilistic planning).

use std::fmt::Debug;

use super::{Next, Operator, Plan};

/// One node of a [`ContingentPlan`].
#[derive(Clone, Debug, PartialEq)]
pub struct PolicyNode<O, Z> {
    /// The operator, or `None` at a leaf where the policy was cut off (depth cap).
    pub operator: Option<O>,
    /// Successor after an actuating operator (no observation); `None` ends the plan.
    pub then: Option<usize>,
    /// Successors after a sensing operator, by observation.
    pub branches: Vec<(Z, usize)>,
}

/// A policy graph, executed from `root`. Cycles are allowed (a policy that loops back to its
/// root runs until a node without successor is reached, or for ever).
#[derive(Clone, Debug, PartialEq)]
pub struct ContingentPlan<O, Z> {
    /// The nodes; edges are indices into this list.
    pub nodes: Vec<PolicyNode<O, Z>>,
    /// The first node.
    pub root: usize,
}

impl<O, Z> Default for ContingentPlan<O, Z> {
    fn default() -> Self {
        Self {
            nodes: Vec::new(),
            root: 0,
        }
    }
}

impl<O, Z> ContingentPlan<O, Z> {
    /// An empty plan; the first node added is the root.
    pub fn new() -> Self {
        Self::default()
    }

    fn push(&mut self, operator: Option<O>) -> usize {
        self.nodes.push(PolicyNode {
            operator,
            then: None,
            branches: Vec::new(),
        });
        self.nodes.len() - 1
    }

    /// Adds a node executing `operator`; returns its index.
    pub fn add(&mut self, operator: O) -> usize {
        self.push(Some(operator))
    }

    /// Adds a leaf without operator (a depth-capped end of the policy).
    pub fn add_leaf(&mut self) -> usize {
        self.push(None)
    }

    /// After the actuating operator of `from`, go to `to`.
    pub fn then(&mut self, from: usize, to: usize) -> &mut Self {
        if let Some(node) = self.nodes.get_mut(from) {
            node.then = Some(to);
        }
        self
    }

    /// After the sensing operator of `from` observed `observation`, go to `to`.
    pub fn on(&mut self, from: usize, observation: Z, to: usize) -> &mut Self {
        if let Some(node) = self.nodes.get_mut(from) {
            node.branches.push((observation, to));
        }
        self
    }
}

impl<O, Z> Plan for ContingentPlan<O, Z>
where
    O: Operator,
    Z: Clone + Debug + PartialEq + 'static,
{
    type Operator = O;
    type Observation = Z;
    type Step = usize;

    fn start(&self) -> Option<usize> {
        (!self.nodes.is_empty()).then_some(self.root)
    }

    fn operator(&self, step: &usize) -> Option<&O> {
        self.nodes.get(*step)?.operator.as_ref()
    }

    fn operator_name<'a>(&'a self, operator: &'a O) -> &'a str {
        operator.name()
    }

    fn next(&self, step: &usize, observation: Option<&Z>) -> Next<usize> {
        let Some(node) = self.nodes.get(*step) else {
            return Next::NoBranch;
        };
        match observation {
            Some(z) => node
                .branches
                .iter()
                .find(|(label, _)| label == z)
                .map_or(Next::NoBranch, |(_, to)| Next::Step(*to)),
            None => node.then.map_or(Next::Done, Next::Step),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn branches_follow_observations_and_cycles_are_kept() {
        let mut plan = ContingentPlan::<String, bool>::new();
        let listen = plan.add("listen".into());
        let open = plan.add("open".into());
        plan.on(listen, true, open).on(listen, false, listen);
        plan.then(open, listen);
        assert_eq!(plan.start(), Some(listen));
        assert_eq!(plan.next(&listen, Some(&true)), Next::Step(open));
        assert_eq!(plan.next(&listen, Some(&false)), Next::Step(listen));
        assert_eq!(plan.next(&open, None), Next::Step(listen));
        let leaf = plan.add_leaf();
        assert_eq!(plan.operator(&leaf), None);
        assert_eq!(plan.next(&leaf, Some(&true)), Next::NoBranch);
        assert_eq!(plan.next(&leaf, None), Next::Done);
    }
}
