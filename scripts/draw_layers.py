#!/usr/bin/env python3
# Draws docs/architecture.svg from the layer table in cmake/check_layers.cmake:
#   python3 scripts/draw_layers.py   (run from anywhere; paths are relative to this script)
import re
from pathlib import Path
ROOT = Path(__file__).resolve().parent.parent
allowed={}
for line in open(ROOT / 'cmake' / 'check_layers.cmake'):
    m=re.match(r'set\(allowed_(\w+) "([^"]*)"\)',line)
    if m: allowed[m.group(1)]=[x for x in m.group(2).split(';') if x]
bw=225; bh=58; gap_y=46; top=80; W=1040
cols=[15, 260, 505, 750]
layout={'protocol':(0,1.5),'specimen':(1,1.5),'scene':(2,1.5),'engine':(3,1),'measure':(4,3),
'contact':(4,0),'neighbour':(4,1),'hydrate':(5,0),'boundary':(5,1),'integrate':(4,2),'io':(5,3),'core':(6,1.5)}
def colx(c):
    i=int(c); f=c-i
    return cols[i]+f*(cols[1]-cols[0]) if i<3 else cols[3]
pos={f:(colx(c), top+r*(bh+gap_y)) for f,(r,c) in layout.items()}
rows=[0]*7
desc={'core':'storage (SoA), errors, time step, threads, damping','hydrate':'Eq. 7, 9-12: phase, properties, envelope',
'io':'CSV, JSON, SVG/PNG, charts, VTK','boundary':'walls, membranes, periodic box, servo','integrate':'damped leapfrog',
'contact':'law parts + composer, hydrate bond','neighbour':'linked cells, brute force','measure':'fields, bands, APR, envelopes',
'engine':'simulation&lt;Config&gt;: the step','scene':'named scene types (scene_config)','specimen':'size distribution, layered compaction',
'protocol':'biaxial test: consolidation, shear, output'}
H=top+len(rows)*(bh+gap_y)+10
out=[f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif">',
'<defs><marker id="a" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#777"/></marker></defs>',
'<rect width="100%" height="100%" fill="white"/>',
'<text x="20" y="30" font-size="18" font-weight="bold">include/mhbs/: who may include whom (arrow: may include)</text>',
'<text x="20" y="50" font-size="12" fill="#555">Drawn from the table in cmake/check_layers.cmake, which the test architecture.layering enforces;</text>\n<text x="20" y="64" font-size="12" fill="#555">arrows implied by a longer path are left out; mhbs/mhbs.hpp includes the umbrella of every folder.</text>']
def reach(a, seen=None):
    seen=set() if seen is None else seen
    for d in allowed[a]:
        if d not in seen:
            seen.add(d); reach(d, seen)
    return seen
reduced={f:[d for d in deps if not any(d in reach(o) for o in deps if o!=d)] for f,deps in allowed.items()}
for f,deps in reduced.items():
    x,y=pos[f]
    for d in deps:
        X,Y=pos[d]
        sx,sy=x+bw/2,y+bh; ex,ey=X+bw/2,Y
        if Y<y: continue
        if (f,d)==('protocol','io'):  # around the right side, clear of the boxes between
            rx=X+bw+30
            out.append(f'<polyline points="{x+bw:.0f},{y+bh/2:.0f} {rx:.0f},{y+bh/2:.0f} {rx:.0f},{Y+bh/2:.0f} {X+bw:.0f},{Y+bh/2:.0f}" fill="none" stroke="#999" stroke-width="1.2" marker-end="url(#a)" opacity="0.8"/>')
            continue
        out.append(f'<line x1="{sx:.0f}" y1="{sy:.0f}" x2="{ex:.0f}" y2="{ey:.0f}" stroke="#999" stroke-width="1.2" marker-end="url(#a)" opacity="0.8"/>')
for f,(x,y) in pos.items():
    out.append(f'<rect x="{x:.0f}" y="{y:.0f}" width="{bw}" height="{bh}" rx="6" fill="#dbe7f3" stroke="#35618f"/>')
    out.append(f'<text x="{x+bw/2:.0f}" y="{y+24:.0f}" font-size="16" text-anchor="middle" font-weight="bold">{f}/</text>')
    out.append(f'<text x="{x+bw/2:.0f}" y="{y+44:.0f}" font-size="10.5" text-anchor="middle" fill="#333">{desc[f]}</text>')
out.append('</svg>')
open(ROOT / 'docs' / 'architecture.svg', 'w').write('\n'.join(out)+'\n')
