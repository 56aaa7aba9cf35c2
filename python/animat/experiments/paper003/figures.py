"""Figures of `animat run plus-maze`, mirroring paper 003's: the auto-association sequence
(Fig. 4), CA1 at each arm (Figs. 6–7), the similarity bars (Fig. 8), the CA1 → Mhdg
weights across trials (Figs. 9–10) and the summed Mhdg of each decision (Fig. 7C). Each
function returns a matplotlib figure; `save_all` saves them through `run.figure`."""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = [
    "LETTER_A",
    "LETTER_C",
    "auto_association",
    "auto_associator",
    "ca1_patterns",
    "mhdg",
    "save_all",
    "similarity",
    "weights",
]

LETTER_A = ["..###..", ".#...#.", "#.....#", "#######", "#.....#", "#.....#", "#.....#"]
LETTER_C = [".#####.", "#......", "#......", "#......", "#......", "#......", ".#####."]

#: The rate engine's auto-association network of Fig. 4 (as in its Rust test): EC 7 × 7
#: input → CA3 7 × 7 one to one, CA3 → CA3 all to all, BCM-plastic from zero weights.
AUTO_ASSOCIATOR = """
[[areas]]
name = "EC"
rows = 7
cols = 7
role = "input"
[[areas]]
name = "CA3"
rows = 7
cols = 7
fire_threshold = 0.62
[[projections]]
from = "EC"
to = "CA3"
topology = { type = "rectangular", h = 1, w = 1 }
probability = 1
strength = 1.0
[[projections]]
from = "CA3"
to = "CA3"
topology = { type = "nontopo" }
probability = 1
strength = 0
plasticity = { rule = "bcm", eta = 0.5, w_max = 0.08 }
"""


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _letter(rows: list[str]) -> np.ndarray:
    return np.array([[1.0 if c == "#" else 0.0 for c in r] for r in rows], dtype=np.float32)


def auto_associator() -> Any:
    from animat._animat import RateNetwork

    return RateNetwork(AUTO_ASSOCIATOR, seed=0)


def auto_association() -> tuple[Any, dict[str, float]]:
    """Fig. 4: train on 'A' and 'C' (2 × 13 cycles each with BCM), then recall each from
    a cue with 30 % of its pixels removed; the CA3 state after each cycle."""
    net = auto_associator()
    letters = {"A": _letter(LETTER_A), "C": _letter(LETTER_C)}
    for _ in range(2):
        for img in letters.values():
            net.reset_activity()
            net.set_input("EC", img.ravel().tolist())
            net.run(13, learn=True)
    rng = np.random.default_rng(0)
    plt = _plt()
    fig, axes = plt.subplots(2, 7, figsize=(10, 3.4), layout="constrained")
    scores = {}
    for row, (name, img) in enumerate(letters.items()):
        cue = img.ravel().copy()
        on = np.flatnonzero(cue)
        cue[rng.choice(on, size=len(on) * 3 // 10, replace=False)] = 0.0
        net.reset_activity()
        net.set_input("EC", cue.tolist())
        im = axes[row, 0].imshow(cue.reshape(7, 7), cmap="gray_r", vmin=0, vmax=1)
        axes[row, 0].set_title(f"cue {name}", fontsize=8)
        for k in range(1, 7):
            net.run(2)
            axes[row, k].imshow(net.activity("CA3"), cmap="gray_r", vmin=0, vmax=1)
            axes[row, k].set_title(f"cycle {2 * k}", fontsize=8)
        out = net.activity("CA3").ravel()
        scores[name] = float(np.corrcoef(out, img.ravel())[0, 1]) if out.std() > 0 else 0.0
    for ax in axes.ravel():
        ax.set_xticks([])
        ax.set_yticks([])
    fig.colorbar(im, ax=axes, label="activity (rate, 0–1)", shrink=0.8)
    fig.suptitle("Fig. 4: CA3 auto-association recalls 'A' and 'C' from partial cues")
    return fig, scores


def ca1_patterns(close: dict[str, np.ndarray], inter: dict[str, np.ndarray]) -> Any:
    """Figs. 6–7: CA1 at the end of each arm (close view) and at the intersection."""
    plt = _plt()
    arms = list(close)
    fig, axes = plt.subplots(
        2, len(arms), figsize=(2.4 * len(arms) + 1, 5), squeeze=False, layout="constrained"
    )
    for k, arm in enumerate(arms):
        for row, (what, d) in enumerate((("arm end", close), ("intersection", inter))):
            ax = axes[row, k]
            im = ax.imshow(d[arm], cmap="viridis", vmin=0, vmax=1)
            ax.set_title(f"{arm}: {what} ({int((d[arm] > 0).sum())} active)", fontsize=8)
            ax.set_xticks([])
            ax.set_yticks([])
    fig.colorbar(im, ax=axes, label="CA1 activity (rate, 0–1)", shrink=0.8)
    fig.suptitle("Figs. 6–7: CA1 activity facing each arm (units on the 2-D CA1 grid)")
    return fig


def similarity(inter: dict[str, np.ndarray], close: dict[str, np.ndarray]) -> Any:
    """Fig. 8: correlation of the intersection CA1 pattern with each arm-end pattern."""
    plt = _plt()
    arms = list(close)
    m = np.array(
        [
            [
                float(np.corrcoef(inter[a].ravel(), close[b].ravel())[0, 1])
                if inter[a].std() > 0 and close[b].std() > 0
                else 0.0
                for b in arms
            ]
            for a in arms
        ]
    )
    fig, ax = plt.subplots(figsize=(7, 3.6))
    width = 0.8 / len(arms)
    for j, b in enumerate(arms):
        shift = (j - (len(arms) - 1) / 2) * width
        ax.bar(np.arange(len(arms)) + shift, m[:, j], width, label=f"arm end {b}")
    ax.axhline(0.6, color="k", lw=0.8, ls="--")
    ax.set_xticks(np.arange(len(arms)), [f"intersection → {a}" for a in arms], fontsize=8)
    ax.set_ylabel("CA1 correlation (Pearson, unitless)")
    ax.set_xlabel("the intersection view towards each arm")
    ax.set_title("Fig. 8: same heading (matching bar) vs other headings")
    ax.legend(fontsize=7)
    return fig


def weights(w: np.ndarray, arms: list[str], results: list[dict[str, Any]]) -> Any:
    """Figs. 9–10: CA1 → Mhdg weights onto the Mhdg units of each arm's direction after
    each trial (w: trials + 1 × arms × CA1)."""
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(8, 6))
    x = np.arange(w.shape[0])
    for k, arm in enumerate(arms):
        axes[0].plot(x, w[:, k, :].mean(axis=1), marker="o", label=arm)
    for r in results:
        mark = "★" if r["found"] else "·"
        axes[0].annotate(
            f"{_short(r['start'])}→{_short(r['choice'])}{mark}",
            (r["trial"], 0),
            xycoords=("data", "axes fraction"),
            fontsize=7,
            ha="center",
            va="bottom",
        )
    axes[0].set_xlabel("trial (0: before the first)")
    axes[0].set_ylabel("mean CA1 → Mhdg weight (unitless)")
    axes[0].legend(fontsize=7)
    axes[0].set_title("Fig. 10: weights onto the arms' directions across trials (★: found)")
    img = w.transpose(1, 0, 2).reshape(len(arms) * w.shape[0], -1)
    im = axes[1].imshow(img, aspect="auto", cmap="magma", interpolation="nearest")
    fig.colorbar(im, ax=axes[1], label="CA1 → Mhdg weight (unitless)")
    axes[1].set_yticks(
        [k * w.shape[0] + w.shape[0] / 2 for k in range(len(arms))], [f"→ {a}" for a in arms]
    )
    axes[1].set_xlabel("CA1 unit (index)")
    axes[1].set_ylabel("arm direction; trials 0…N")
    axes[1].set_title("Fig. 9: each weight (rows: trials 0…N per direction)")
    return fig


def _short(arm: str | None) -> str:
    """An arm's compass word's initial (its name's first letter otherwise), - for none."""
    if arm is None:
        return "-"
    for w in ("east", "north", "west", "south"):
        if w in arm:
            return w[0].upper()
    return arm[0]


def mhdg(results: list[dict[str, Any]]) -> Any:
    """Fig. 7C: the summed Mhdg of each decision (a trial that never decided: zeros)."""
    plt = _plt()
    n = max((len(r["mhdg"]) for r in results), default=0) or 1
    m = np.array([r["mhdg"] or [0.0] * n for r in results])
    fig, ax = plt.subplots(figsize=(8, 3.6))
    im = ax.imshow(m, aspect="auto", cmap="viridis", extent=(0, 360, len(m) + 0.5, 0.5))
    fig.colorbar(im, ax=ax, label="summed Mhdg activity (rate)")
    ax.set_xlabel("Mhdg preferred direction (°)")
    ax.set_ylabel("trial (number)")
    for r in results:
        if r["decoded"] is not None:
            ax.plot(r["decoded"], r["trial"], "r+")
    ax.set_title("Fig. 7C: summed Mhdg per decision (+: decoded)")
    return fig


def save_all(
    run: Any,
    close: dict[str, np.ndarray],
    inter: dict[str, np.ndarray],
    w: np.ndarray,
    maze: Any,
    results: list[dict[str, Any]],
) -> None:
    """Every figure of the run, through `run.figure` (nothing without a folder or with
    figures off)."""
    if run.folder is None or run.config.record.figures == "none":
        return
    run.figure(auto_association()[0], "auto_association")
    if close:
        run.figure(ca1_patterns(close, inter), "ca1_patterns")
        run.figure(similarity(inter, close), "similarity")
    run.figure(weights(w, [a.name for a in maze.arms], results), "ca1_mhdg_weights")
    run.figure(mhdg(results), "mhdg")
