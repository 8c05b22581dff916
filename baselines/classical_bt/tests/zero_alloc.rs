//! Steady-state ticking allocates nothing: a counting global allocator watches thousands
//! of ticks of a tree that uses every kind of built-in control node and decorator, ports
//! read from literals and from the blackboard, and an observer; and of a tree of the
//! switch, loop and blackboard nodes (LoopString is left out: each item it takes is a new
//! `String`).
// A counting allocator has to implement the unsafe GlobalAlloc trait.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use classical_bt::{Factory, Status, input_port, output_port};

struct Counting;

thread_local! {
    /// Allocations of this thread, so that tests running side by side do not count each
    /// other's.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn steady_state_ticks_do_not_allocate() {
    let mut factory = Factory::new();
    factory.register_simple_action(
        "Count",
        vec![input_port::<i64>("step"), output_port::<i64>("out")],
        |ctx| {
            let step = ctx.input::<i64>("step")?;
            ctx.set_output("out", step * 2)?;
            Ok(Status::Success)
        },
    );
    factory.register_simple_condition("Even", vec![input_port::<i64>("v")], |ctx| {
        Ok(ctx.input::<i64>("v")? % 2 == 0)
    });
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main">
        <Parallel success_count="-1" failure_count="-1">
          <ReactiveSequence>
            <Count step="3" out="{x}"/>
            <Even v="{x}"/>
            <SubTree ID="Inner" value="{x}"/>
          </ReactiveSequence>
          <Repeat num_cycles="3"><Inverter><AlwaysFailure/></Inverter></Repeat>
          <RetryUntilSuccessful num_attempts="2"><ForceSuccess><AlwaysFailure/></ForceSuccess></RetryUntilSuccessful>
          <Timeout msec="100000"><SequenceWithMemory><AlwaysSuccess/><AlwaysSuccess/></SequenceWithMemory></Timeout>
          <IfThenElse><AlwaysFailure/><AlwaysFailure/><AlwaysSuccess/></IfThenElse>
        </Parallel>
      </BehaviorTree>
      <BehaviorTree ID="Inner">
        <Fallback><ReactiveFallback><AlwaysFailure/><Even v="{value}"/></ReactiveFallback><AlwaysSuccess/></Fallback>
      </BehaviorTree>
    </root>"#;
    let mut tree = factory.build_from_xml(xml, "alloc").unwrap();
    let changes = std::rc::Rc::new(std::cell::Cell::new(0usize));
    let sink = changes.clone();
    tree.set_observer(move |_| sink.set(sink.get() + 1));
    for _ in 0..10 {
        assert_eq!(tree.tick_once().unwrap(), Status::Success);
    }
    let before = allocations();
    for _ in 0..5000 {
        assert_eq!(tree.tick_once().unwrap(), Status::Success);
    }
    let after = allocations();
    assert_eq!(after - before, 0, "allocations during steady-state ticking");
    assert!(changes.get() > 5000, "the observer was called");
}

#[test]
fn steady_state_ticks_of_the_loop_switch_and_blackboard_nodes_do_not_allocate() {
    let xml = r#"<root BTCPP_format="4">
      <BehaviorTree ID="Main">
        <Sequence>
          <SetBlackboard value="b" output_key="v"/>
          <Fallback><WasEntryUpdated entry="v"/><AlwaysSuccess/></Fallback>
          <SkipUnlessUpdated entry="v"><AlwaysSuccess/></SkipUnlessUpdated>
          <RunOnce><AlwaysFailure/></RunOnce>
          <Sleep msec="0"/>
          <Switch3 variable="{v}" case_1="a" case_2="b">
            <AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/>
          </Switch3>
          <LoopInt queue="1;2;3" value="{n}"><AlwaysSuccess/></LoopInt>
          <UnsetBlackboard key="n"/>
        </Sequence>
      </BehaviorTree>
    </root>"#;
    let mut tree = Factory::new().build_from_xml(xml, "alloc").unwrap();
    for _ in 0..20 {
        tree.tick_once().unwrap();
    }
    let before = allocations();
    let mut successes = 0;
    for _ in 0..5000 {
        successes += usize::from(tree.tick_once().unwrap() == Status::Success);
    }
    let after = allocations();
    assert_eq!(after - before, 0, "allocations during steady-state ticking");
    assert!(
        successes > 500,
        "the tree went round: {successes} successes"
    );
}
