"""Make the figures of README.md and docs/ from the program itself.

    python docs/figures/make.py          # writes docs/figures/*.png and figures.json

figures.json records the drawn curve of every figure; tests/test_figures.py draws
them again and compares, so a change to the drawing fails the tests until this
script is run again.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent / "bench"))

import knotasp  # noqa: E402
from knotasp.drawing.layout import geometry  # noqa: E402
from knotasp.drawing.picture import draw_state, save  # noqa: E402


def figures():
    """name -> (state, drawing keywords, title)."""
    from network_bench import random_state
    overhand = knotasp.load("overhand")
    return {
        "overhand": (overhand.initial, {"fixed": overhand.fixed, "segments": True,
                                        "grasp": ["L_{3b,r}"]},
                     "the overhand knot (paper Fig. 7, S1), left end fixed, L_{3b,r} grasped"),
        "fig2": (knotasp.load("fig2").initial, {}, "the paper's Fig. 2 state"),
        "random12": (random_state(12, 3), {}, "a random 12-crossing state"),
    }


def record(state) -> dict:
    """What figures.json keeps of a drawing: its state, its number of points and
    moments of its curve (sums of the coordinates, and of them weighted by the
    point's index), which change with any change to the drawing."""
    import numpy as np
    p = geometry(state).points
    i = np.arange(len(p))[:, None]
    return {"state": state.renumbered().notation(), "points": len(p),
            "moments": [round(float(x), 9) for x in (*p.sum(axis=0), *(i * p).sum(axis=0))]}


def case_study():
    """The case study's best plan (paper Fig. 7) and the Fig. 2 state's raveling
    network (paper Fig. 6), as drawn, and what figures.json keeps of them."""
    task = knotasp.load("overhand")
    best = knotasp.solve(task, manipulators=3).plans[0]
    network = knotasp.network("fig2")
    plan_record = {"operations": best.operations,
                   "grasps": [[str(g) for g in s.grasps] for s in best.steps],
                   "states": [record(s) for s in best.states]}
    network_record = {"states": [record(d["state"]) for _, d in network.nodes(data=True)],
                      "transitions": sorted([u, v, d["type"]]
                                            for u, v, d in network.edges(data=True))}
    return task, best, network, plan_record, network_record


def simulated():
    """The case study's plan 2, as knotasp ranks it, executed on the physical rope (the
    sim extra): the settled rope at the start and after each step."""
    from knotasp.sim.movie import storyboard
    from knotasp.sim.run import simulate
    task = knotasp.load("overhand")
    plan = knotasp.solve(task, plans=2, manipulators=3).plans[1]
    run = simulate(plan.states, plan.steps, task.fixed)
    fig = storyboard(run, task.fixed, title="the case study, plan 2, on the physical rope: "
                                            "knotasp simulate (MuJoCo's cable)")
    fig.savefig(HERE / "simulated.png", dpi=100)


#: the random raveling task of bench/sim_coverage.py's random group (its index k, seed 1)
#: whose closed loop the README shows: a step failed, and the new plan reached the goal
REPLANNED = 4


def replanned():
    """A random raveling task run closed loop on a rope of its own (seed 1): the motion
    search on the model, a step the rope did not execute, the new plan from what it
    reached, to the straight rope."""
    from knotasp.rules.encoding import Encoding
    from knotasp.search.options import Limits
    from knotasp.rules.sampling import random_state
    from knotasp.search.replan import replanner
    from knotasp.sim.movie import storyboard
    from knotasp.sim.run import simulate
    from knotasp.sim.search import MotionSearch
    k = REPLANNED
    s = random_state(3 + k % 4, 1000 + k)
    fixed = ("left",) if k % 2 else ()
    kinds = Encoding(("raveling",))
    p = knotasp.plan(s, knotasp.parse("E_l-E_r"), encoding=kinds, fixed=fixed,
                     rank_time=10).plans[0]
    # no time limit on the search: the same candidates are tried on any machine
    how = MotionSearch(free_hands=1, seconds=float("inf"))
    run = simulate(p.states, p.steps, fixed, seed=1, search=how,
                   replan=replanner(p.states[-1], fixed, encoding=kinds,
                                    limits=Limits(rank_time=10)), budget=6)
    assert run.replans and run.goal_reached, "the README's closed loop no longer replans"
    fig = storyboard(run, fixed, title=f"a random {s.n}-crossing state raveled closed loop "
                                       f"on a rope of its own (seed 1): {run.replans} "
                                       "replan(s), the goal reached")
    fig.savefig(HERE / "replanned.png", dpi=100)


def twisted():
    """The paper's Fig. 10 on the physical rope: the loop a twisted rope makes, seen
    along the axis the loop opens about, in both twist directions."""
    import matplotlib.pyplot as plt
    import numpy as np
    from knotasp.sim.movie import draw_rope
    from knotasp.sim.twist import twisted_loop
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.6))
    for ax, direction in zip(axes, "+-"):
        r = twisted_loop(direction, beyond=2.0)
        c = r.curve - r.curve.mean(axis=0)
        basis = np.linalg.svd(c)[2]                    # the rope's own plane, seen from
        if np.cross(basis[0], basis[1]) @ basis[2] < 0:  # its normal, right-handed
            basis[2] = -basis[2]
        draw_rope(ax, c @ basis.T + [0, 0, 0.01], fixed=("left",))
        ax.set_title(f"twisted {'left' if direction == '+' else 'right'}-handed: the loop "
                     f"{r.state.notation()}\nappears at {r.twist:.1f} rad (Greenhill: "
                     f"{r.greenhill:.2f} rad); 2 rad more", fontsize=8)
    fig.suptitle("the paper's Fig. 10 on the physical rope: knotasp.sim.twist", fontsize=9)
    fig.tight_layout()
    fig.savefig(HERE / "twisted.png", dpi=100)


def classroom() -> None:
    """Screenshots of the classroom page (knotasp serve) in headless Chromium: the
    state page after RO_IV(C3) with why RO_II(C3,C4) applies, the network of Fig. 2,
    the case study planned, the rules for Fig. 2 and an exercise."""
    import shutil

    from playwright.sync_api import sync_playwright

    from knotasp.serve.local import CHROMIUM_ARGS, plan_task, serving, show_knot
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("no Chromium: the classroom screenshots are not made", file=sys.stderr)
        return
    lesson = str(HERE.parent / "examples" / "exercises.yaml")
    with serving("--exercises", lesson) as url, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        page.set_default_timeout(120_000)
        page.goto(url)
        show_knot(page, "fig2")
        page.click("button[data-op='RO_IV(C3)']")
        page.wait_for_function("document.querySelectorAll('#breadcrumb li').length == 2")
        page.click("button[aria-label='why RO_II(C3,C4) applies']")
        page.wait_for_function("document.getElementById('why').textContent.includes('applies')")
        page.screenshot(path=str(HERE / "classroom-state.png"), full_page=True)
        page.click("#undo-button")
        page.wait_for_function("document.querySelectorAll('#breadcrumb li').length == 1")
        page.click("#tab-network")
        page.click("#network-button")
        page.wait_for_selector("#network g.node image")
        page.wait_for_timeout(4000)  # the small drawings load one by one
        # the whole network, as the page scrolls it
        style = page.add_style_tag(content="#network { max-height: none; }")
        page.screenshot(path=str(HERE / "classroom-network.png"), full_page=True)
        style.evaluate("s => s.remove()")
        page.click("#tab-rules")
        page.wait_for_selector("#rules .rule.derives")
        page.locator("#rules .rule.derives").first.scroll_into_view_if_needed()
        page.screenshot(path=str(HERE / "classroom-rules.png"))
        # an exercise: a move off every optimal plan (RO_I(C3) leaves two steps to go)
        page.goto(url + "exercises?n=2")
        page.wait_for_function("document.body.dataset.judged == '0'")
        page.click("button[data-move='RO_I(C3)']")
        page.wait_for_function("document.body.dataset.judged == '1'")
        page.screenshot(path=str(HERE / "classroom-exercise.png"), full_page=True)
        page.goto(url)
        page.click("#tab-state")
        show_knot(page, "overhand")
        plan_task(page, fixed="left", grasped="right", manipulators=3)
        page.wait_for_function("document.getElementById('why-optimal').textContent"
                               ".includes('separated by')")
        page.screenshot(path=str(HERE / "classroom-plan.png"), full_page=True)
        browser.close()


if __name__ == "__main__":
    from knotasp.drawing.picture import draw_network, draw_plan
    data = {}
    for name, (state, kw, title) in figures().items():
        g = geometry(state)
        save(draw_state(g, title=title, **kw), HERE / f"{name}.png")
        data[name] = record(state)
    task, best, network, plan_record, network_record = case_study()
    save(draw_plan(best.states, best.steps, fixed=task.fixed,
                   title="the case study, plan 1 (paper Fig. 7): knotasp solve overhand "
                         "--manipulators 3"), HERE / "storyboard.png")
    save(draw_network(network, title="the raveling network of the Fig. 2 state (paper "
                                      "Fig. 6): knotasp network fig2"), HERE / "network.png")
    data["storyboard"] = plan_record
    data["network"] = network_record
    (HERE / "figures.json").write_text(json.dumps(data, indent=1) + "\n")
    simulated()
    replanned()
    twisted()
    classroom()
