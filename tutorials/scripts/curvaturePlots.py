#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Pictures of the patchCurvature results of an OpenFOAM case.

    curvaturePlots.py field   CASE TIME PATCH FIELD OUTPUT.png
        the face field FIELD (e.g. patchCurvature:H) on the patch PATCH at TIME,
        read from the case's ascii polyMesh and field files
    curvaturePlots.py history DATFILE OUTPUT.png [COLUMN ...]
        the columns (default: constraint) of a patchCurvature.dat over time
    curvaturePlots.py column  DATFILE COLUMN
        print the last value of a column of a patchCurvature.dat

The readers and plots behind bin/curvaturePlot (the command for users, with
--help) live here too.  Needs numpy and matplotlib; writes nothing into the
case.
"""

import glob
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

import numpy as np


class PlotError(RuntimeError):
    """Input that cannot be plotted (a missing or unreadable file, an
    unknown name): the message says what and where."""


def _body(path):
    """The file's text after its FoamFile header (ascii files only)."""
    with open(path, encoding="latin-1") as f:
        text = f.read()
    if "FoamFile" in text:
        end = text.index("}", text.index("FoamFile")) + 1
        if re.search(r"\bformat\s+binary\s*;", text[:end]):
            raise PlotError(f"{path} is binary: convert the case with "
                            "foamFormatConvert (writeFormat ascii), or draw "
                            "the .vtp (writeVtk yes)")
        text = text[end:]
    return text


def read_points(polyMesh):
    text = _body(os.path.join(polyMesh, "points"))
    text = text[text.index("("):]
    number = r"([^()\s]+)"
    vector = r"\(\s*" + r"\s+".join([number] * 3) + r"\s*\)"
    return np.array(re.findall(vector, text), dtype=float)


def read_faces(polyMesh):
    text = _body(os.path.join(polyMesh, "faces"))
    text = text[text.index("(") + 1:]
    return [[int(i) for i in m.split()]
            for m in re.findall(r"\d+\(([^()]*)\)", text)]


#: An OpenFOAM word (a patch name: motorBike_frt-fairing:001%1 too)
_WORD = r"[^\s{}();\"]+"


def _keyword(name):
    """A dictionary keyword name, followed by its block."""
    return r"(?<![^\s{};])" + re.escape(name) + r"\s*\{"


def read_boundary(polyMesh):
    text = _body(os.path.join(polyMesh, "boundary"))
    return {m.group(1): (int(m.group(2)), int(m.group(3))) for m in
            re.finditer(r"(" + _WORD + r")\s*\{[^}]*?nFaces\s+(\d+);[^}]*?"
                        r"startFace\s+(\d+);", text)}


def read_patch_values(path, patch, size):
    text = _body(path)
    start = re.search(_keyword(patch), text)
    block = text[start.end():text.index("}", start.end())]
    match = re.search(r"nonuniform\s+(?:List<scalar>\s*)?(\d+)\s*\((.*?)\)",
                      block, re.S)
    if match:
        return np.array(match.group(2).split(), dtype=float)
    value = float(re.search(r"uniform\s+(\S+);", block).group(1))
    return np.full(size, value)


def polyMesh_dir(case, time):
    """The polyMesh of that time (a moving mesh) or of constant."""
    moved = os.path.join(case, time, "polyMesh")
    if os.path.isfile(os.path.join(moved, "points")):
        return moved, os.path.join(case, "constant", "polyMesh")
    constant = os.path.join(case, "constant", "polyMesh")
    return constant, constant


# ----------------------------------------------------------------------------
# The wall: points, faces and a value per face or per point
# ----------------------------------------------------------------------------

class Wall:
    """Points, faces (lists of point labels) and the values of a quantity
    to colour them by: face_values (one per face) or point_values (one
    per point); label says where they come from."""

    def __init__(self, points, faces, quantity, face_values=None,
                 point_values=None, label=""):
        self.points = np.asarray(points, dtype=float)
        self.faces = faces
        self.quantity = quantity
        self.face_values = face_values
        self.point_values = point_values
        self.label = label

    def face_centres(self):
        return np.array([self.points[f].mean(axis=0) for f in self.faces])


def case_wall(case, time, patches, field):
    """The faces of the patches at the time (moving meshes too) with the
    patch values of the face field (a volScalarField) of that time."""
    pointsDir, topoDir = polyMesh_dir(case, time)
    if not os.path.isfile(os.path.join(topoDir, "faces")):
        raise PlotError(f"no ascii polyMesh in {topoDir}")
    path = os.path.join(case, time, field)
    if not os.path.isfile(path):
        raise PlotError(f"no field {field} in {os.path.join(case, time)}")
    points = read_points(pointsDir)
    faces = read_faces(topoDir)
    boundary = read_boundary(topoDir)
    wallFaces, values = [], []
    for patch in patches:
        if patch not in boundary:
            raise PlotError(f"no patch {patch} in {topoDir}/boundary; "
                            f"patches: {' '.join(boundary)}")
        nFaces, start = boundary[patch]
        wallFaces += faces[start:start + nFaces]
        values.append(read_patch_values(path, patch, nFaces))
    where = (" ".join(patches) if len(patches) <= 4
             else f"{len(patches)} patches")
    return Wall(points, wallFaces, field,
                face_values=np.concatenate(values),
                label=f"{field} on {where}, time {time}")


def _vtk_array(element):
    text = element.text or ""
    if element.get("format", "ascii") != "ascii":
        raise PlotError("only ascii VTK arrays are read (as patchCurvature "
                        "and surfaceCurvature write them)")
    return np.array(text.split(), dtype=float)


def read_vtp(path):
    """Points, faces and the named cell and point arrays of an ascii .vtp
    (the surface patchCurvature writes with writeVtk yes, or
    surfaceCurvature -vtk)."""
    try:
        piece = ElementTree.parse(path).getroot().find("PolyData/Piece")
    except (OSError, ElementTree.ParseError) as error:
        raise PlotError(f"cannot read {path}: {error}") from None
    if piece is None:
        raise PlotError(f"{path} is not a VTK PolyData file")
    points = _vtk_array(piece.find("Points/DataArray")).reshape(-1, 3)
    polys = {a.get("Name"): _vtk_array(a).astype(int)
             for a in piece.findall("Polys/DataArray")}
    ends = polys["offsets"]
    starts = np.concatenate(([0], ends[:-1]))
    faces = [polys["connectivity"][s:e].tolist()
             for s, e in zip(starts, ends)]
    arrays = {}
    for where in ("CellData", "PointData"):
        arrays[where] = {a.get("Name"): _vtk_array(a)
                         for a in piece.findall(where + "/DataArray")
                         if a.get("NumberOfComponents", "1") == "1"}
    return points, faces, arrays["CellData"], arrays["PointData"]


def vtp_wall(paths, quantity, at="faces"):
    """The surfaces of one or more .vtp files (the pieces of a parallel
    run) coloured by the quantity's face values, or with at="points" by
    its point values."""
    allPoints, allFaces, values = [], [], []
    offset = 0
    for path in paths:
        points, faces, cellData, pointData = read_vtp(path)
        data = cellData if at == "faces" else pointData
        if quantity not in data:
            raise PlotError(f"no {at[:-1]} array {quantity} in {path}; "
                            f"arrays: {' '.join(data) or 'none'}")
        allPoints.append(points)
        allFaces += [[i + offset for i in f] for f in faces]
        values.append(data[quantity])
        offset += len(points)
    points = np.concatenate(allPoints)
    values = np.concatenate(values)
    where = os.path.join(*os.path.abspath(paths[0]).split(os.sep)[-3:])
    label = f"{quantity} ({at}), {where}"
    if at == "faces":
        return Wall(points, allFaces, quantity, face_values=values,
                    label=label)
    return Wall(points, allFaces, quantity, point_values=values, label=label)


def csv_wall(path, quantity):
    """The points of a surfaceCurvature -csv file with their values (no
    faces: the picture shows the points)."""
    try:
        with open(path) as f:
            header = f.readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError) as error:
        raise PlotError(f"cannot read {path}: {error}") from None
    if header[:3] != ["x", "y", "z"] or quantity not in header:
        raise PlotError(f"{path} has no columns x,y,z,{quantity}; "
                        f"columns: {','.join(header)}")
    return Wall(data[:, :3], [], quantity,
                point_values=data[:, header.index(quantity)],
                label=f"{quantity} (points), {os.path.basename(path)}")


def _time_folders(folder):
    """The time folders of a folder, in time order."""
    timed = []
    for entry in os.listdir(folder):
        try:
            timed.append((float(entry), entry))
        except ValueError:
            continue
    return [entry for _, entry in sorted(timed)]


def _header_patches(case, name, time):
    """The patches the .dat header of the function object name lists, of
    the file whose rows reach time (the last that starts at or before it:
    a restart's, or one that an edit of the entries during the run began;
    the first where none does)."""
    try:
        files = dat_files(os.path.join(case, "postProcessing", name))
    except PlotError:
        return None
    covering = [f for f in files
                if float(os.path.basename(os.path.dirname(f))) <= float(time)]
    return header_patches(read_dat_header((covering or files)[-1]))


def _note_patches(path):
    """The patches of a field file's note (the configuration that wrote
    it: 'patches 2(floor bump), ...'); None without a note, or where it
    abbreviates a long list."""
    with open(path, errors="replace") as f:
        header = f.read(4000)
    match = re.search(r'note\s+"patches \d+\(([^)"]*)\)', header)
    return match.group(1).split() if match else None


def header_patches(header):
    """The patch names of a .dat header's 'Patches : 2(floor bump)'."""
    match = re.fullmatch(r"\d*\((.*)\)", header.get("Patches", ""))
    return match.group(1).split() if match else None


def short_patch_list(header, most=4):
    """The patches of a .dat header for a title: its patch groups where
    they cover whole groups (header 'patchGroups'), at most `most`
    names, then a count."""
    patches = header_patches(header) or ["?"]
    group = re.fullmatch(r"\d*\((.*)\)", header.get("patchGroups", ""))
    names = group.group(1).split() if group else patches
    if names == patches and len(patches) <= most:
        return ("patch " if len(patches) == 1 else "patches ") \
            + " ".join(patches)
    shown = " ".join(names[:most]) + (" ..." if len(names) > most else "")
    return f"{shown} ({len(patches)} patches)"


def wall_from(source, quantity="totalCurvature", at="faces", name=None,
              time=None, patches=None):
    """The wall of a .vtp file (or a folder of them: the pieces of a
    parallel run), a surfaceCurvature csv, or a case's fields
    <name>:<quantity> at a time (default the latest that has them) on the
    patches (default those of the function object's .dat header)."""
    if os.path.isfile(source):
        if source.endswith(".vtp"):
            return vtp_wall([source], quantity, at)
        if source.endswith(".csv"):
            return csv_wall(source, quantity)
        raise PlotError(f"{source}: neither .vtp nor .csv")
    if not os.path.isdir(source):
        raise PlotError(f"{source}: no such file or directory")
    pieces = sorted(os.path.join(source, f) for f in os.listdir(source)
                    if f.endswith(".vtp"))
    if pieces:
        return vtp_wall(pieces, quantity, at)
    if at != "faces":
        raise PlotError("a case's fields give face values; point values "
                        "come from the .vtp (writeVtk yes) or a csv")

    suffix = ":" + quantity
    times = [time] if time else _time_folders(source)[::-1]
    for t in times:
        folder = os.path.join(source, t)
        fields = sorted(f[:-len(suffix)] for f in os.listdir(folder)
                        if f.endswith(suffix)) if os.path.isdir(folder) \
            else []
        if name is not None:
            fields = [f for f in fields if f == name]
        if fields:
            break
    else:
        where = f"time {time}" if time else "any time folder"
        raise PlotError(f"no field {name or '<name>'}{suffix} in {where} of "
                        f"{source}")
    if len(fields) > 1:
        raise PlotError(f"fields of {len(fields)} function objects at time "
                        f"{t}: choose one with --name ({' '.join(fields)})")
    field = fields[0] + suffix
    if not patches:
        patches = _note_patches(os.path.join(source, t, field)) \
            or _header_patches(source, fields[0], t)
    if not patches:
        # The selected patches: those the field has values on
        _, topoDir = polyMesh_dir(source, t)
        text = _body(os.path.join(source, t, field))
        patches = [p for p in read_boundary(topoDir)
                   if re.search(_keyword(p) + r"[^}]*nonuniform", text)]
    return case_wall(source, t, patches, field)


def write_wall_data(wall, path):
    """What the picture shows, as csv (17 digits): x,y,z of each face
    centre (or point) and its value."""
    if wall.face_values is not None:
        where, values = wall.face_centres(), wall.face_values
    else:
        where, values = wall.points, wall.point_values
    np.savetxt(path, np.column_stack([where, values]), delimiter=",",
               fmt="%.17g", header=f"x,y,z,{wall.quantity}", comments="")


def plot_wall(wall, output, size=(1000, 800), view=None, limits=None,
              log=False, title=None):
    """The wall in 3D, each face (or point) coloured by its value."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    values = (wall.face_values if wall.face_values is not None
              else wall.point_values)
    shown = np.log10(np.maximum(values, 1e-300)) if log else values
    lo, hi = limits if limits else (shown.min(), shown.max())
    if hi - lo < 1e-12 * max(1.0, abs(hi)):
        lo, hi = lo - 1e-6, hi + 1e-6
    norm = plt.Normalize(lo, hi)

    dpi = 100
    fig = plt.figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
    ax = fig.add_subplot(projection="3d")
    if wall.face_values is not None:
        colours = plt.cm.viridis(norm(shown))
        ax.add_collection3d(Poly3DCollection(
            [wall.points[f] for f in wall.faces], facecolors=colours,
            edgecolors="k", linewidths=0.1))
        used = wall.points[sorted({i for f in wall.faces for i in f})]
    else:
        if wall.faces:
            ax.add_collection3d(Poly3DCollection(
                [wall.points[f] for f in wall.faces], facecolors="0.9",
                edgecolors="0.6", linewidths=0.1, alpha=0.3))
        ax.scatter(*wall.points.T, c=shown, cmap="viridis", norm=norm, s=6,
                   depthshade=False)
        used = wall.points
    # True proportions, in a box of the wall's extents (at least a quarter
    # of the largest, so that a flat wall's axis can be read)
    low, high = used.min(axis=0), used.max(axis=0)
    extent = np.maximum(high - low, max((high - low).max(), 1e-300) / 4)
    centre = (low + high) / 2
    for setter, c, e in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre,
                            extent):
        setter(c - e / 2, c + e / 2)
    ax.set_box_aspect(extent)
    ax.locator_params(nbins=4)
    if view:
        ax.view_init(*view)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    mappable = plt.cm.ScalarMappable(norm=norm, cmap="viridis")
    fig.colorbar(mappable, ax=ax, shrink=0.7,
                 label=("log10 " if log else "") + wall.quantity)
    ax.set_title(title or wall.label)
    fig.savefig(output, dpi=dpi)
    plt.close(fig)
    print(f"Wrote {output}")


def plot_field(case, time, patch, field, output):
    plot_wall(case_wall(case, time, [patch], field), output, size=(840, 720))


# ----------------------------------------------------------------------------
# The .dat files: the constraint and the counts per time
# ----------------------------------------------------------------------------

def read_dat(path):
    names, rows = None, []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if line.startswith("# Time"):
                names = [c.strip() for c in line[1:].split("\t") if c.strip()]
            elif line.strip() and not line.startswith("#"):
                rows.append([float(v) for v in line.split()])
                if len(rows[-1]) != len(rows[0]):
                    raise PlotError(
                        f"{path}, line {number}: {len(rows[-1])} values, "
                        f"the rows before it {len(rows[0])} (rows of "
                        "another configuration: an edit of the entries "
                        "during the run before libcurvature began a new "
                        "file for them)")
    return names, np.array(rows)


def read_dat_header(path):
    """The '# Key : value' lines of a patchCurvature.dat (Patches, p,
    aggregate, includeBoundary, polygons)."""
    header = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            match = re.match(r"#\s*(\w+)\s*:\s*(.*\S)", line)
            if match:
                header[match.group(1)] = match.group(2)
    return header


class History:
    """The rows of one function object's .dat files in time order: names
    (the columns), rows (one per time), header (of the first file),
    starts (the time folders: a run and its restarts)."""

    def __init__(self, names, rows, header, starts):
        self.names, self.rows = names, rows
        self.header, self.starts = header, starts

    def column(self, name):
        if name not in self.names:
            raise PlotError(f"no column {name}; columns: "
                            f"{' '.join(self.names)}")
        return self.rows[:, self.names.index(name)]

    def flag_names(self):
        return [n[2:-1] for n in self.names if re.fullmatch(r"n\(\w+\)", n)]


def dat_files(source, name=None):
    """The patchCurvature.dat files of source, in time order: a .dat
    file; a postProcessing/<name> folder (one file per time folder, as
    restarts make them); or a case, whose postProcessing holds one
    function object of that type, or the one called name."""
    if os.path.isfile(source):
        return [source]
    if not os.path.isdir(source):
        raise PlotError(f"{source}: no such file or directory")

    def timed(folder):
        # A second run from the same time writes patchCurvature_<time>.dat
        # beside the first one (OpenFOAM's writeFile): the newer file
        # holds the newer rows
        paths = []
        for t in _time_folders(folder):
            found = glob.glob(os.path.join(folder, t, "patchCurvature*.dat"))
            found = [f for f in found if re.fullmatch(
                r"patchCurvature(_[^/]*)?\.dat", os.path.basename(f))]
            paths += sorted(found, key=lambda f: (os.path.getmtime(f), f))
        return paths

    files = timed(source)
    if files:
        return files
    base = os.path.join(source, "postProcessing")
    if not os.path.isdir(base):
        raise PlotError(f"no patchCurvature.dat in {source} (neither a "
                        "case with postProcessing/ nor a function object's "
                        "folder of time folders)")
    objects = {entry: timed(os.path.join(base, entry))
               for entry in sorted(os.listdir(base))}
    objects = {k: v for k, v in objects.items() if v}
    if name is not None:
        if name not in objects:
            raise PlotError(f"no patchCurvature.dat of {name} in {base}; "
                            f"found: {' '.join(objects) or 'none'}")
        return objects[name]
    if len(objects) != 1:
        raise PlotError(f"{len(objects)} patchCurvature function objects "
                        f"in {base}: choose one with --name "
                        f"({' '.join(objects) or 'none'})")
    return next(iter(objects.values()))


def read_history(files):
    """The rows of the .dat files concatenated in time order.  A restart
    from time t0 writes a new folder t0 whose rows replace those of
    earlier folders after t0 (and at t0, where it has one)."""
    pieces = []
    for path in files:
        names, rows = read_dat(path)
        if names is None:
            raise PlotError(f"{path} is not a patchCurvature.dat "
                            "(no '# Time' header line)")
        rows = rows.reshape(-1, len(names))
        # The time folder: the run's (or the restart's) start time
        start = (float(os.path.basename(os.path.dirname(path)))
                 if len(files) > 1 else rows[0, 0] if len(rows) else 0.0)
        pieces.append((start, names, rows))

    names = list(pieces[0][1])
    for _, more, _ in pieces[1:]:
        names += [n for n in more if n not in names]

    def same(a, b):
        return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))

    kept = []
    for k, (start, columns, rows) in enumerate(pieces):
        later = pieces[k + 1:]
        for row in rows:
            t = row[0]
            if any(s < t and not same(s, t) for s, _, _ in later):
                continue
            if any(np.any([same(t, u) for u in r[:, 0]])
                   for _, _, r in later):
                continue
            full = np.full(len(names), np.nan)
            full[[names.index(c) for c in columns]] = row
            kept.append(full)
    rows = np.array(kept).reshape(-1, len(names))
    rows = rows[np.argsort(rows[:, 0], kind="stable")]
    return History(names, rows, read_dat_header(files[0]),
                   [s for s, _, _ in pieces])


def history_title(header):
    """The history's title: its patches and its aggregate as the .dat
    header describes it (e.g. 'p-norm, p = 3, over faces')."""
    aggregate = header.get("aggregate", "aggregate unknown").strip('"')
    return f"{short_patch_list(header)}, {aggregate}"


def plot_run(history, output, size=(1000, 800), title=None, log=False):
    """The constraint value over time, and below it the count of points
    of every flag that occurs, with the included points; dashed lines at
    restarts."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dpi = 100
    fig, (top, bottom) = plt.subplots(
        2, 1, sharex=True, figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
    time = history.column("Time")
    marker = "o-" if len(time) <= 50 else "-"
    top.plot(time, history.column("constraint"), marker, ms=3)
    top.set_ylabel("constraint value")
    if log:
        top.set_yscale("log")
    bottom.plot(time, history.column("nIncludedPoints"), marker, ms=3,
                color="k", label="included points")
    for flag in history.flag_names():
        counts = history.column(f"n({flag})")
        if np.nanmax(counts) > 0:
            bottom.plot(time, counts, marker, ms=3, label=flag)
    bottom.set_ylabel("points")
    bottom.set_xlabel("time")
    bottom.legend(fontsize="small", ncol=2)
    for axes in (top, bottom):
        axes.grid(True)
        for start in history.starts[1:]:
            axes.axvline(start, color="0.5", ls="--", lw=0.8)
    top.set_title(title or history_title(history.header))
    fig.tight_layout()
    fig.savefig(output, dpi=dpi)
    plt.close(fig)
    print(f"Wrote {output}")


def write_history_data(history, path):
    """The rows plotted, every column, as csv (17 digits)."""
    np.savetxt(path, history.rows, delimiter=",", fmt="%.17g",
               header=",".join(history.names), comments="")


def plot_history(dat, output, columns):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names, rows = read_dat(dat)
    fig, ax = plt.subplots(figsize=(7, 4))
    for column in columns or ["constraint"]:
        ax.plot(rows[:, 0], rows[:, names.index(column)], "o-",
                label=column)
    ax.set_xlabel("time")
    ax.legend()
    ax.grid(True)
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print(f"Wrote {output}")


def main(argv):
    if len(argv) >= 6 and argv[0] == "field":
        plot_field(*argv[1:6])
    elif len(argv) >= 3 and argv[0] == "history":
        plot_history(argv[1], argv[2], argv[3:])
    elif len(argv) == 3 and argv[0] == "column":
        names, rows = read_dat(argv[1])
        print(repr(rows[-1, names.index(argv[2])]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
