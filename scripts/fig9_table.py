#!/usr/bin/env python3
"""The Fig. 9 target's numbers from `examples/joint_load_share.rs` files (docs/studies/fig9.md):
τ at half Dmin (linear between the records either side), the peak τ and where, the most
dilation, the mean τ over 1–1.5 mm and its ratio to τ at half Dmin (the target: at least
1.15, with the dilation rising), the dilation's change over 1–1.5 mm, the share of σn the
ordinary contacts across the joint carry at half Dmin and at 1.25 mm, and the cracks.
Usage: scripts/fig9_table.py DMIN_MM FILE [FILE ...]   (Markdown rows on stdout)"""
import sys


def rows(path):
    out = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.replace("|", " ").split()
        # u tau sigma_n dn | SJ_n SJ_tau share | LIN_n LIN_tau LIN_contacts share | BOND_n | cracks loose
        out.append(dict(u=float(f[0]), tau=float(f[1]), dn=float(f[3]), lin=int(f[9]),
                        lin_share=float(f[10]), cracks=int(f[12])))
    return out


def at(rs, u, key):
    for a, b in zip(rs, rs[1:]):
        if a["u"] <= u <= b["u"]:
            w = (u - a["u"]) / (b["u"] - a["u"]) if b["u"] > a["u"] else 0.0
            return a[key] + w * (b[key] - a[key])
    raise SystemExit(f"no records around {u} mm")


def main():
    dmin = float(sys.argv[1])
    print("| file | τ at 0.5 Dmin (MPa) | peak τ (MPa) at | most dilation (mm) | mean τ 1–1.5 mm | ratio | dilation change 1–1.5 mm | ordinary contacts' share of σn at 0.5 Dmin / 1.25 mm | cracks |")
    print("|---|---|---|---|---|---|---|---|---|")
    for path in sys.argv[2:]:
        rs = rows(path)
        half = at(rs, 0.5 * dmin, "tau")
        peak = max(rs, key=lambda r: r["tau"])
        window = [r for r in rs if 1.0 <= r["u"] <= 1.5]
        mean = sum(r["tau"] for r in window) / len(window)
        ddn = at(rs, 1.5, "dn") - at(rs, 1.0, "dn")
        print(f"| {path} | {half:.3f} | {peak['tau']:.3f} at {peak['u']:.2f} mm "
              f"| {max(r['dn'] for r in rs):.3f} | {mean:.3f} | {mean / half:.2f} | {ddn:+.3f} "
              f"| {at(rs, 0.5 * dmin, 'lin_share'):.2f} / {at(rs, 1.25, 'lin_share'):.2f} | {rs[-1]['cracks']} |")


if __name__ == "__main__":
    main()
