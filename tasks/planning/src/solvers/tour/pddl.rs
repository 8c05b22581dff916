//! PDDL output of a tour problem, so an external planner (POPF, OPTIC, Fast Downward with
//! action costs, ...) can solve the same problem the built-in planner solves.

use std::fmt::Write;

use super::problem::TourProblem;

/// Name of the PDDL domain.
pub const DOMAIN_NAME: &str = "waypoint_tour";

/// The PDDL domain: one `goto_waypoint` action whose cost is the distance between the two
/// waypoints, added to `total-cost`.
pub fn domain() -> String {
    format!(
        "(define (domain {DOMAIN_NAME})
  (:requirements :strips :typing :action-costs)
  (:types waypoint)
  (:predicates
    (robot_at ?wp - waypoint)
    (visited ?wp - waypoint))
  (:functions
    (distance ?from ?to - waypoint) - number
    (total-cost) - number)
  (:action goto_waypoint
    :parameters (?from ?to - waypoint)
    :precondition (robot_at ?from)
    :effect (and
      (not (robot_at ?from))
      (robot_at ?to)
      (visited ?to)
      (increase (total-cost) (distance ?from ?to)))))
"
    )
}

/// The PDDL problem named `name`: the waypoints as objects, the robot at the start (which
/// counts as visited), every finite distance between distinct waypoints (three decimals),
/// every target to be visited, minimizing `total-cost`.
pub fn problem(tour: &TourProblem, name: &str) -> String {
    let wps = tour.waypoints();
    let names: Vec<&str> = wps.iter().map(|w| w.name.as_str()).collect();
    let mut out = String::new();
    // Writing into a String cannot fail.
    let _ = writeln!(out, "(define (problem {name})");
    let _ = writeln!(out, "  (:domain {DOMAIN_NAME})");
    let _ = writeln!(out, "  (:objects {} - waypoint)", names.join(" "));
    let _ = writeln!(out, "  (:init");
    let _ = writeln!(out, "    (robot_at {})", names[0]);
    let _ = writeln!(out, "    (visited {})", names[0]);
    let _ = writeln!(out, "    (= (total-cost) 0)");
    for (i, from) in names.iter().enumerate() {
        for (j, to) in names.iter().enumerate() {
            let d = tour.cost(i, j);
            if i != j && d.is_finite() {
                let _ = writeln!(out, "    (= (distance {from} {to}) {d:.3})");
            }
        }
    }
    let _ = writeln!(out, "  )");
    let goals: Vec<String> = names[1..]
        .iter()
        .map(|n| format!("(visited {n})"))
        .collect();
    let _ = writeln!(out, "  (:goal (and {}))", goals.join(" "));
    let _ = writeln!(out, "  (:metric minimize (total-cost)))");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::tour::problem::Waypoint;
    use nalgebra::{DMatrix, Point2};

    /// An s-expression, enough of PDDL's syntax to read the writer's output back.
    #[derive(Debug, PartialEq)]
    enum Sexp {
        Atom(String),
        List(Vec<Sexp>),
    }

    fn parse(text: &str) -> Sexp {
        let spaced = text.replace('(', " ( ").replace(')', " ) ");
        let mut tokens = spaced.split_whitespace();
        let first = tokens.next().expect("empty input");
        let tree = read(first, &mut tokens);
        assert_eq!(tokens.next(), None, "trailing tokens");
        tree
    }

    fn read<'a>(token: &'a str, rest: &mut impl Iterator<Item = &'a str>) -> Sexp {
        match token {
            "(" => {
                let mut items = Vec::new();
                loop {
                    let t = rest.next().expect("unbalanced parentheses");
                    if t == ")" {
                        return Sexp::List(items);
                    }
                    items.push(read(t, rest));
                }
            }
            ")" => panic!("unexpected )"),
            atom => Sexp::Atom(atom.to_string()),
        }
    }

    fn atom(s: &Sexp) -> &str {
        match s {
            Sexp::Atom(a) => a,
            Sexp::List(_) => panic!("expected an atom, got {s:?}"),
        }
    }

    fn list(s: &Sexp) -> &[Sexp] {
        match s {
            Sexp::List(l) => l,
            Sexp::Atom(_) => panic!("expected a list, got {s:?}"),
        }
    }

    fn section<'a>(define: &'a [Sexp], key: &str) -> &'a [Sexp] {
        define
            .iter()
            .filter_map(|s| match s {
                Sexp::List(l) if l.first().map(atom) == Some(key) => Some(&l[1..]),
                _ => None,
            })
            .next()
            .unwrap_or_else(|| panic!("no {key} section"))
    }

    fn sample() -> TourProblem {
        let inf = f64::INFINITY;
        let wps = vec![
            Waypoint::new("start", Point2::new(0.0, 0.0)),
            Waypoint::new("wp_a", Point2::new(1.0, 0.0)),
            Waypoint::new("wp_b", Point2::new(2.0, 0.0)),
        ];
        let costs =
            DMatrix::from_row_slice(3, 3, &[0.0, 1.25, 2.5, 1.25, 0.0, inf, 2.5, 1.0 / 3.0, 0.0]);
        TourProblem::new(wps, costs).unwrap()
    }

    #[test]
    fn problem_text_is_exact() {
        let expected = "(define (problem visit3)
  (:domain waypoint_tour)
  (:objects start wp_a wp_b - waypoint)
  (:init
    (robot_at start)
    (visited start)
    (= (total-cost) 0)
    (= (distance start wp_a) 1.250)
    (= (distance start wp_b) 2.500)
    (= (distance wp_a start) 1.250)
    (= (distance wp_b start) 2.500)
    (= (distance wp_b wp_a) 0.333)
  )
  (:goal (and (visited wp_a) (visited wp_b)))
  (:metric minimize (total-cost)))
";
        assert_eq!(problem(&sample(), "visit3"), expected);
    }

    #[test]
    fn problem_parses_back_to_the_same_costs() {
        let tour = sample();
        let tree = parse(&problem(&tour, "p"));
        let define = list(&tree);
        assert_eq!(atom(&define[0]), "define");
        let objects: Vec<&str> = section(define, ":objects").iter().map(atom).collect();
        assert_eq!(objects, vec!["start", "wp_a", "wp_b", "-", "waypoint"]);
        let index = |n: &str| objects.iter().position(|o| *o == n).unwrap();
        let mut read_back = DMatrix::from_element(3, 3, f64::INFINITY);
        read_back.fill_diagonal(0.0);
        for fact in section(define, ":init") {
            let f = list(fact);
            if atom(&f[0]) == "=" && matches!(&f[1], Sexp::List(l) if atom(&l[0]) == "distance") {
                let args = list(&f[1]);
                let v: f64 = atom(&f[2]).parse().unwrap();
                read_back[(index(atom(&args[1])), index(atom(&args[2])))] = v;
            }
        }
        for i in 0..3 {
            for j in 0..3 {
                let (a, b) = (read_back[(i, j)], tour.cost(i, j));
                assert!(a == b || (a - b).abs() < 5e-4, "({i}, {j}): {a} vs {b}");
            }
        }
        let goal = list(&section(define, ":goal")[0]);
        assert_eq!(goal.len(), 3);
        let metric: Vec<&Sexp> = section(define, ":metric").iter().collect();
        assert_eq!(atom(metric[0]), "minimize");
    }

    #[test]
    fn domain_declares_the_costed_action() {
        let tree = parse(&domain());
        let define = list(&tree);
        let name = list(&define[1]);
        assert_eq!((atom(&name[0]), atom(&name[1])), ("domain", DOMAIN_NAME));
        assert!(
            section(define, ":requirements")
                .iter()
                .any(|r| atom(r) == ":action-costs")
        );
        let action = section(define, ":action");
        assert_eq!(atom(&action[0]), "goto_waypoint");
        let text = domain();
        assert!(text.contains("(increase (total-cost) (distance ?from ?to))"));
    }
}
