"""Figures of `animat run plus-maze`, mirroring paper 003's: the auto-association sequence
(Fig. 4), CA1 at each arm (Figs. 6–7), the similarity bars (Fig. 8), the CA1 → Mhdg
weights across trials (Figs. 9–10) and the summed Mhdg of each decision (Fig. 7C)."""

from __future__ import annotations

from typing import Any

import numpy as np

from animat.plots import _save
from animat.runfolder import RunFolder

__all__ = [
    "LETTER_A",
    "LETTER_C",
    "auto_association",
    "auto_associator",
    "ca1_patterns",
    "mhdg",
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


def auto_association(folder: RunFolder) -> dict[str, float]:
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
    fig, axes = plt.subplots(2, 7, figsize=(10, 3.4))
    scores = {}
    for row, (name, img) in enumerate(letters.items()):
        cue = img.ravel().copy()
        on = np.flatnonzero(cue)
        cue[rng.choice(on, size=len(on) * 3 // 10, replace=False)] = 0.0
        net.reset_activity()
        net.set_input("EC", cue.tolist())
        axes[row, 0].imshow(cue.reshape(7, 7), cmap="gray_r", vmin=0, vmax=1)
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
    fig.suptitle("Fig. 4: CA3 auto-association recalls 'A' and 'C' from partial cues")
    _save(fig, folder.file("figures/auto_association.png"))
    return scores


def ca1_patterns(
    folder: RunFolder, close: dict[str, np.ndarray], inter: dict[str, np.ndarray]
) -> None:
    """Figs. 6–7: CA1 at the end of each arm (close view) and at the intersection."""
    if not close:
        return
    plt = _plt()
    arms = list(close)
    fig, axes = plt.subplots(2, len(arms), figsize=(2.4 * len(arms), 5))
    for k, arm in enumerate(arms):
        for row, (what, d) in enumerate((("arm end", close), ("intersection", inter))):
            ax = axes[row, k]
            ax.imshow(d[arm], cmap="viridis", vmin=0, vmax=1)
            ax.set_title(f"{arm}: {what} ({int((d[arm] > 0).sum())} active)", fontsize=8)
            ax.set_xticks([])
            ax.set_yticks([])
    fig.suptitle("Figs. 6–7: CA1 activity facing each arm")
    _save(fig, folder.file("figures/ca1_patterns.png"))


def similarity(
    folder: RunFolder,
    same: list[float],
    inter: dict[str, np.ndarray],
    close: dict[str, np.ndarray],
) -> None:
    """Fig. 8: correlation of the intersection CA1 pattern with each arm-end pattern."""
    if not close:
        return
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
    width = 0.2
    for j, b in enumerate(arms):
        ax.bar(np.arange(len(arms)) + (j - 1.5) * width, m[:, j], width, label=f"arm end {b}")
    ax.axhline(0.6, color="k", lw=0.8, ls="--")
    ax.set_xticks(np.arange(len(arms)), [f"intersection → {a}" for a in arms], fontsize=8)
    ax.set_ylabel("CA1 correlation")
    ax.set_title("Fig. 8: same heading (matching bar) vs other headings")
    ax.legend(fontsize=7)
    _save(fig, folder.file("figures/similarity.png"))


def weights(
    folder: RunFolder, w: np.ndarray, arms: list[str], results: list[dict[str, Any]]
) -> None:
    """Figs. 9–10: CA1 → Mhdg weights onto the east, north, west and south units after
    each trial (w: trials + 1 × 4 × CA1)."""
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(8, 6))
    x = np.arange(w.shape[0])
    for k, arm in enumerate(arms):
        axes[0].plot(x, w[:, k, :].mean(axis=1), marker="o", label=arm)
    for r in results:
        mark = "★" if r["found"] else "·"
        axes[0].annotate(
            f"{r['start'][0]}→{(r['choice'] or '-')[0]}{mark}",
            (r["trial"], 0),
            xycoords=("data", "axes fraction"),
            fontsize=7,
            ha="center",
            va="bottom",
        )
    axes[0].set_xlabel("trial (0: before the first)")
    axes[0].set_ylabel("mean CA1 → Mhdg weight")
    axes[0].legend(fontsize=7)
    axes[0].set_title("Fig. 10: weights onto the four arm directions across trials")
    img = w.transpose(1, 0, 2).reshape(len(arms) * w.shape[0], -1)
    axes[1].imshow(img, aspect="auto", cmap="magma", interpolation="nearest")
    axes[1].set_yticks(
        [k * w.shape[0] + w.shape[0] / 2 for k in range(len(arms))], [f"→ {a}" for a in arms]
    )
    axes[1].set_xlabel("CA1 unit")
    axes[1].set_title("Fig. 9: each weight (rows: trials 0…N per direction)")
    _save(fig, folder.file("figures/ca1_mhdg_weights.png"))


def mhdg(folder: RunFolder, results: list[dict[str, Any]]) -> None:
    """Fig. 7C: the summed Mhdg of each decision."""
    plt = _plt()
    m = np.array([r["mhdg"] for r in results])
    fig, ax = plt.subplots(figsize=(8, 3.6))
    ax.imshow(m, aspect="auto", cmap="viridis", extent=(0, 360, len(m) + 0.5, 0.5))
    ax.set_xlabel("Mhdg preferred direction (°)")
    ax.set_ylabel("trial")
    for r in results:
        if r["decoded"] is not None:
            ax.plot(r["decoded"], r["trial"], "r+")
    ax.set_title("Fig. 7C: summed Mhdg per decision (+: decoded)")
    _save(fig, folder.file("figures/mhdg.png"))
