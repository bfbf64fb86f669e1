"""The paper's §3.2 experiments on its distorted-cube meshes: a TetGen unit
cube (-pq1.414a0.00033: 6,815 tets, 1,631 nodes; the paper's had 6,797 and
1,576) stretched z' = 3z, compressed z' = z/3 and sheared z' = z + 1.5y (the
paper prints z' = 1.5y, which flattens the whole mesh).

1. Table 2: every tet with EAS < 0.2 is removed by each method in turn
   (Remove Degenerate Tets with CompareRepairs, nothing changed); the method
   giving the best local quality, when that is better than before, is counted.
2. The threshold optimisation: penalty = ideal quality (the best method's, or
   the quality as it was when every method lowers it) minus the quality after
   removal by the method the classification picks; the sum over all three
   meshes minimised over the EE, NE and SE thresholds on a grid.
3. The claim: Reconnect then Remove, with the default thresholds, on each
   mesh: degenerate tets left (and how many have an interior node), nodes
   touched, minimum dihedral angle beside the reconnection-only result.

    pvpython Examples/table2.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/table2
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from localremesh_tools import meshes  # noqa: E402
from localremesh_tools.pipeline import cell_array as cells, load_plugin, producer, tets_of  # noqa: E402
from paraview import servermanager, simple  # noqa: E402

PAPER_TABLE2 = {"compress": (75, 1, 0), "stretch": (72, 1, 33), "shear": (96, 10, 44)}
PAPER_THRESHOLDS = {"EE": 0.18, "NE": 0.21, "SE": 0.2}


def comparison(src):
    """Per tet with EAS < 0.2: quality before, after each method (NaN: cannot), and the measures."""
    data = servermanager.Fetch(simple.ComputeEENEQuality(Input=simple.RemoveDegenerateTets(
        Input=src, CompareRepairs=1)))
    chosen = ~np.isnan(cells(data, "RepairQualityBefore"))
    table = {name: cells(data, name)[chosen] for name in
             ["RepairQualityBefore", "RepairQualityTypeI", "RepairQualityTypeII", "RepairQualityTypeIII",
              "RepairQualityTypeIV", "EE", "NE", "SE", "EAS", "NFReal", "EECrossing"]}
    return table


def table2(t):
    """Counts of the best method among I, II, IV (the paper's columns), where it improves."""
    after = np.column_stack([t["RepairQualityTypeI"], t["RepairQualityTypeII"], t["RepairQualityTypeIV"]])
    filled = np.where(np.isnan(after), -np.inf, after)
    best = np.argmax(filled, axis=1)
    improves = filled[np.arange(len(best)), best] > t["RepairQualityBefore"]
    return tuple(int(np.count_nonzero(improves & (best == k))) for k in range(3))


def penalties(t, ee, ne, se):
    """Sum of ideal minus achieved quality for thresholds (ee, ne, se) (arrays, broadcast)."""
    before = t["RepairQualityBefore"]
    after = {k: np.where(np.isnan(t["RepairQualityType" + k]), before, t["RepairQualityType" + k])
             for k in ("I", "II", "III", "IV")}
    ideal = np.maximum(before, np.max(np.column_stack(list(after.values())), axis=1))
    # priority IV, II, III, I (§2.3); III by EAS < 0.2 and NF real (all these tets have EAS < 0.2)
    is4 = t["SE"][None, :] < se[:, None]
    is2 = ~is4 & (t["NE"][None, :] < ne[:, None])
    is3 = ~is4 & ~is2 & (t["NFReal"][None, :] > 0)
    is1 = ~is4 & ~is2 & ~is3 & (t["EE"][None, :] < ee[:, None]) & (t["EECrossing"][None, :] > 0)
    achieved = np.where(is4, after["IV"], np.where(is2, after["II"], np.where(
        is3, after["III"], np.where(is1, after["I"], before))))
    return np.sum(ideal[None, :] - achieved, axis=1)


def optimise(tables, step):
    grid = np.round(np.arange(0.05, 0.4 + 1e-9, step), 4)
    ee, ne, se = (g.ravel() for g in np.meshgrid(grid, grid, grid, indexing="ij"))
    total = np.zeros(len(ee))
    for t in tables:
        for chunk in range(0, len(ee), 4096):
            part = slice(chunk, chunk + 4096)
            total[part] += penalties(t, ee[part], ne[part], se[part])
    best = int(np.argmin(total))
    paper = sum(float(penalties(t, np.array([PAPER_THRESHOLDS["EE"]]), np.array([PAPER_THRESHOLDS["NE"]]),
                                np.array([PAPER_THRESHOLDS["SE"]]))[0]) for t in tables)
    return {"EE": ee[best], "NE": ne[best], "SE": se[best], "penalty": total[best], "paper_penalty": paper}


def repaired(src, points):
    reconnected = simple.ReconnectDPFlips(Input=src)
    removed = simple.RemoveDegenerateTets(Input=reconnected)
    out = servermanager.Fetch(removed)
    q_rec = servermanager.Fetch(simple.ComputeEENEQuality(Input=reconnected))
    q_out = servermanager.Fetch(simple.ComputeEENEQuality(Input=removed))
    types = cells(q_out, "DegenerateType")
    conn = tets_of(out)
    on_boundary = meshes.boundary_node_mask(conn, out.GetNumberOfPoints())
    degenerate = (types >= 1) & (types <= 4)
    interior = degenerate & ~np.all(on_boundary[conn], axis=1)
    moved, created, deleted = out.GetFieldData().GetArray("NodeChanges").GetTuple(0)
    return {"left": [int(np.count_nonzero(types == k)) for k in (1, 2, 3, 4)],
            "left_interior": int(np.count_nonzero(interior)),
            "before": [int(np.count_nonzero(cells(q_rec, "DegenerateType") == k)) for k in (1, 2, 3, 4)],
            "nodes": (int(moved), int(created), int(deleted)), "points": len(points),
            "min_dihedral_reconnected": float(cells(q_rec, "MinDihedralAngle").min()),
            "min_dihedral": float(cells(q_out, "MinDihedralAngle").min()),
            "inverted": int(np.count_nonzero(types == 5))}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--output", default="table2")
    parser.add_argument("--step", type=float, default=0.01, help="threshold grid step")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    load_plugin(args.plugin)
    lines = ["# The paper's §3.2 on TetGen unit cubes (6,815 tets, 1,631 nodes), EAS < 0.2", "",
             "## Table 2: the method giving the best local quality, where it improves", "",
             "| mesh | tets with EAS < 0.2 | Type I | Type II | Type IV | paper: I | II | IV | none improves |",
             "|---|---|---|---|---|---|---|---|---|"]
    tables, claims, totals, paper_totals = [], {}, np.zeros(3, int), np.zeros(3, int)
    for kind in ["compress", "stretch", "shear"]:
        points, tets = meshes.tetgen_cube(deformation=kind, cache_dir=args.output)
        t = comparison(producer(meshes.to_unstructured_grid(points, tets)))
        tables.append(t)
        counts = table2(t)
        totals += counts
        paper_totals += PAPER_TABLE2[kind]
        lines.append("| %s | %d | %d | %d | %d | %d | %d | %d | %d |" % (
            (kind, len(t["EAS"])) + counts + PAPER_TABLE2[kind] + (len(t["EAS"]) - sum(counts),)))
        claims[kind] = repaired(producer(meshes.to_unstructured_grid(points, tets)), points)
    lines.append("| all | %d | %d | %d | %d | %d | %d | %d | |" % (
        (sum(len(t["EAS"]) for t in tables),) + tuple(totals) + tuple(paper_totals)))
    best = optimise(tables, args.step)
    lines += ["", "## Threshold optimisation (penalty: ideal minus achieved quality, summed)", "",
              "| | EE | NE | SE | penalty |", "|---|---|---|---|---|",
              "| ours (grid step %g) | %.2f | %.2f | %.2f | %.3f |" % (args.step, best["EE"], best["NE"], best["SE"],
                                                                  best["penalty"]),
              "| paper's thresholds | 0.18 | 0.21 | 0.20 | %.3f |" % best["paper_penalty"], "",
              "## Reconnect, then Remove Degenerate Tets (default thresholds)", "",
              "| mesh | Type I-IV after Reconnect | left after Remove | left with an interior node | nodes moved / "
              "created / deleted (of) | min dihedral: Reconnect only | after Remove | inverted |",
              "|---|---|---|---|---|---|---|---|"]
    for kind, c in claims.items():
        moved, created, deleted = c["nodes"]
        lines.append("| %s | %s | %s | %d | %d / %d / %d (%d, %.1f%%) | %.2f | %.2f | %d |" % (
            kind, " / ".join(map(str, c["before"])), " / ".join(map(str, c["left"])), c["left_interior"],
            moved, created, deleted, c["points"], 100.0 * (moved + created + deleted) / c["points"],
            c["min_dihedral_reconnected"], c["min_dihedral"], c["inverted"]))
    # the paper's claim, with the aim: every degenerate tet with an
    # interior node removed, none inverted, under 5% of the nodes touched
    missed = [kind for kind, c in claims.items()
              if c["left_interior"] or c["inverted"] or sum(c["nodes"]) >= 0.05 * c["points"]]
    lines += ["", "claim %s" % ("missed on " + ", ".join(missed) if missed else
                                "met: no degenerate tet with an interior node left, none inverted, "
                                "under 5% of the nodes touched, on every mesh")]
    text = "\n".join(lines) + "\n"
    print(text)
    with open(os.path.join(args.output, "table2.md"), "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
