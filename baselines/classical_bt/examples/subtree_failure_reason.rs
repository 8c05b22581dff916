//! A failure reason written inside a SubTree reaches the caller only through a remapped port.
//!
//! A SubTree runs in its own blackboard scope, as in BehaviorTree.CPP: a leaf inside it that
//! writes its failure reason to the entry `error` writes the SubTree's own `error`, and the
//! caller's `error` stays empty. Remapping the port on the SubTree element
//! (`error="{error}"`, or `_autoremap="true"` for every key) makes the inner key mean the
//! caller's entry. See `docs/subtree-isolation.md`. Run with
//! `cargo run -p classical_bt --example subtree_failure_reason`.

use classical_bt::{BtError, Factory, Status, TickCtx, Tree};

/// The subtree: a drive that fails and says why in `error`.
const DRIVE: &str = r#"
  <BehaviorTree ID="Drive">
    <Sequence>
      <FailWithReason/>
    </Sequence>
  </BehaviorTree>"#;

/// Builds the main tree with the SubTree element `subtree` and runs it once.
fn run(factory: &Factory, subtree: &str) -> Result<Tree, Box<dyn std::error::Error>> {
    let xml = format!(
        r#"<root BTCPP_format="4" main_tree_to_execute="Main">
             <BehaviorTree ID="Main">{subtree}</BehaviorTree>{DRIVE}
           </root>"#
    );
    let mut tree = factory.build_from_xml(&xml, "<example>")?;
    assert_eq!(tree.tick_once()?, Status::Failure);
    Ok(tree)
}

/// Fails, leaving its reason in the entry `error` of its own blackboard scope.
fn fail_with_reason(ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
    let written = ctx.blackboard().set("error", "the door is shut".to_owned());
    written.map_err(|kind| ctx.error(kind))?;
    Ok(Status::Failure)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut factory = Factory::new();
    factory.register_simple_action("FailWithReason", vec![], fail_with_reason);

    // isolated: the reason stays in the SubTree's scope
    let mut tree = run(&factory, r#"<SubTree ID="Drive"/>"#)?;
    assert!(tree.blackboard().get::<String>("error").is_err());
    println!("without remapping, the caller's `error` is empty");

    // remapped: `error` inside is the caller's `error`
    for subtree in [
        r#"<SubTree ID="Drive" error="{error}"/>"#,
        r#"<SubTree ID="Drive" _autoremap="true"/>"#,
    ] {
        let mut tree = run(&factory, subtree)?;
        let reason = tree.blackboard().get::<String>("error")?;
        assert_eq!(reason, "the door is shut");
        println!("with {subtree}, the caller reads: {reason}");
    }
    Ok(())
}
