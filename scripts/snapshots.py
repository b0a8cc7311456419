"""sinkhole-run's VTK snapshots for the scripts beside this file: reading them, and the erosion
boundary's fit.

The files are the ASCII XML that include/sinkhole/io/vtk.hpp writes (grains_N.vtp: PolyData with
the grains' points and named point arrays; flow_N.vtr: RectilinearGrid with the node coordinates
and named cell arrays), so no VTK library is needed. A script imports this module with
    sys.path.insert(0, os.path.dirname(os.path.realpath(__file__))); import snapshots
"""
import math
import re

_NAMED = re.compile(r'<DataArray type="\w+" Name="(\w+)"[^>]*format="ascii">([^<]*)</DataArray>')
_UNNAMED = re.compile(r'<DataArray type="\w+"(?![^>]*Name=)[^>]*>([^<]*)</DataArray>')


def _read(path, kind):
    try:
        txt = open(path).read()
    except OSError as e:
        raise SystemExit(f'{path}: {e.strerror}')
    if f'type="{kind}"' not in txt[:400]:
        raise SystemExit(f'{path}: not a VTK {kind} file')
    out = {m.group(1): [float(v) for v in m.group(2).split()] for m in _NAMED.finditer(txt)}
    out['time'] = out.pop('TimeValue', [math.nan])[0]
    return txt, out


def _section(txt, tag, path):
    m = re.search(f'<{tag}>(.*?)</{tag}>', txt, re.S)
    if not m:
        raise SystemExit(f'{path}: no <{tag}> section')
    return [[float(v) for v in a.split()] for a in _UNNAMED.findall(m.group(1))]


def read_grains(path, need=('tag',)):
    """A grains_N.vtp: its named point arrays (flat lists), 'points' (flat x y z ...) and 'time' (s)."""
    txt, out = _read(path, 'PolyData')
    out['points'] = _section(txt, 'Points', path)[0]
    for name in need:
        if name not in out:
            raise SystemExit(f'{path}: no {name} array')
    return out


def read_flow(path):
    """A flow_N.vtr: its named cell arrays, 'nodes' (the x, y, z node coordinates) and 'time' (s)."""
    txt, out = _read(path, 'RectilinearGrid')
    out['nodes'] = _section(txt, 'Coordinates', path)
    return out


def boundary_columns(points, tags, diameter, defect_elevation, distance, reach=math.inf, width=None):
    """The boundary between original (tag 0) and supplied grains as the runner fits it
    (include/sinkhole/dem/erosion_angle.hpp): the lowest supplied grain per column of `width`
    (default 2 d) of distance(position) over [0, reach) -- a grain at a negative distance (in the
    defect's opening) in the first column, one at distance None left out -- keeping the columns
    between the defect's elevation and two diameters below the highest original grain (the
    crater's rim). Returns [(column centre, z)]."""
    w = width or 2 * diameter
    columns = math.ceil(reach / w) if math.isfinite(reach) else math.inf
    zmin, top = {}, -math.inf
    for i, tag in enumerate(tags):
        p = points[3 * i:3 * i + 3]
        if tag == 0:
            top = max(top, p[2])
            continue
        r = distance(p)
        if r is None:
            continue
        b = int(r / w) if r > 0 else 0
        if b < columns:
            zmin[b] = min(zmin.get(b, math.inf), p[2])
    return sorted(((b + 0.5) * w, z) for b, z in zmin.items() if defect_elevation <= z <= top - 2 * diameter)


def fit_line(pts):
    """Least-squares z = a + b r through [(r, z)]: (a, b); None with fewer than three points."""
    m = len(pts)
    if m < 3:
        return None
    sr, sz = sum(p[0] for p in pts), sum(p[1] for p in pts)
    srr, srz = sum(p[0] ** 2 for p in pts), sum(p[0] * p[1] for p in pts)
    den = m * srr - sr * sr
    if den <= 0:
        return None
    b = (m * srz - sr * sz) / den
    return (sz - b * sr) / m, b


def erosion_angle_deg(pts):
    """atan(|b|) of the boundary's fit in degrees; nan with fewer than three columns."""
    line = fit_line(pts)
    return math.degrees(math.atan(abs(line[1]))) if line else math.nan
