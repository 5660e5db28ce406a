"""Writers for the file formats ROS description packages ship, with the standard library only:
baseline JPEG (ITU T.81, 4:4:4, the Annex K tables), PNG, COLLADA 1.4.1 with a texture, and
binary glTF 2.0 with the image embedded. The generators of scripts/ use them for test assets."""
import json
import math
import struct
import zlib

# ---------------------------------------------------------------- JPEG (baseline, 4:4:4)
_ZIGZAG = [0, 1, 8, 16, 9, 2, 3, 10, 17, 24, 32, 25, 18, 11, 4, 5, 12, 19, 26, 33, 40, 48, 41,
           34, 27, 20, 13, 6, 7, 14, 21, 28, 35, 42, 49, 56, 57, 50, 43, 36, 29, 22, 15, 23, 30,
           37, 44, 51, 58, 59, 52, 45, 38, 31, 39, 46, 53, 60, 61, 54, 47, 55, 62, 63]
_QL = [16, 11, 10, 16, 24, 40, 51, 61, 12, 12, 14, 19, 26, 58, 60, 55, 14, 13, 16, 24, 40, 57,
       69, 56, 14, 17, 22, 29, 51, 87, 80, 62, 18, 22, 37, 56, 68, 109, 103, 77, 24, 35, 55, 64,
       81, 104, 113, 92, 49, 64, 78, 87, 103, 121, 120, 101, 72, 92, 95, 98, 112, 100, 103, 99]
_QC = [17, 18, 24, 47, 99, 99, 99, 99, 18, 21, 26, 66, 99, 99, 99, 99, 24, 26, 56, 99, 99, 99,
       99, 99, 47, 66, 99, 99, 99, 99, 99, 99] + [99] * 32
_DC_BITS = [[0, 1, 5, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0], [0, 3, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0,
                                                             0, 0, 0, 0]]
_DC_VALS = [list(range(12)), list(range(12))]
_AC_BITS = [[0, 2, 1, 3, 3, 2, 4, 3, 5, 5, 4, 4, 0, 0, 1, 0x7d],
            [0, 2, 1, 2, 4, 4, 3, 4, 7, 5, 4, 4, 0, 1, 2, 0x77]]
_AC_VALS = [bytes.fromhex(
    "01020300041105122131410613516107227114328191a1082342b1c11552d1f02433627282090a161718191a"
    "25262728292a3435363738393a434445464748494a535455565758595a636465666768696a73747576777879"
    "7a838485868788898a92939495969798999aa2a3a4a5a6a7a8a9aab2b3b4b5b6b7b8b9bac2c3c4c5c6c7c8c9"
    "cad2d3d4d5d6d7d8d9dae1e2e3e4e5e6e7e8e9eaf1f2f3f4f5f6f7f8f9fa"), bytes.fromhex(
    "000102031104052131061241510761711322328108144291a1b1c109233352f0156272d10a162434e125f117"
    "18191a262728292a35363738393a434445464748494a535455565758595a636465666768696a737475767778"
    "797a82838485868788898a92939495969798999aa2a3a4a5a6a7a8a9aab2b3b4b5b6b7b8b9bac2c3c4c5c6c7"
    "c8c9cad2d3d4d5d6d7d8d9dae2e3e4e5e6e7e8e9eaf2f3f4f5f6f7f8f9fa")]


def _codes(bits, vals):
    table, code, k = {}, 0, 0
    for length in range(1, 17):
        for _ in range(bits[length - 1]):
            table[vals[k]] = (code, length)
            code, k = code + 1, k + 1
        code <<= 1
    return table


_COS = [[math.cos((2 * x + 1) * u * math.pi / 16) for x in range(8)] for u in range(8)]


def _dct(block):
    out = [0.0] * 64
    for v in range(8):
        for u in range(8):
            s = 0.0
            for y in range(8):
                cy = _COS[v][y]
                row = block[y * 8:y * 8 + 8]
                s += cy * sum(row[x] * _COS[u][x] for x in range(8))
            cu = math.sqrt(0.5) if u == 0 else 1.0
            cv = math.sqrt(0.5) if v == 0 else 1.0
            out[v * 8 + u] = 0.25 * cu * cv * s
    return out


class _Bits:
    def __init__(self):
        self.out, self.acc, self.n = bytearray(), 0, 0

    def put(self, code, length):
        self.acc, self.n = (self.acc << length) | code, self.n + length
        while self.n >= 8:
            byte = (self.acc >> (self.n - 8)) & 0xFF
            self.out.append(byte)
            if byte == 0xFF:
                self.out.append(0)  # byte stuffing
            self.n -= 8

    def flush(self):
        if self.n:
            self.put((1 << (8 - self.n)) - 1, 8 - self.n)


def _magnitude(v):
    size = abs(v).bit_length()
    return size, (v if v >= 0 else v + (1 << size) - 1)


def write_jpeg(path, width, height, pixel):
    """pixel(x, y) -> (r, g, b) in 0..255. Quality as the Annex K tables (about 50)."""
    dc = [_codes(_DC_BITS[t], _DC_VALS[t]) for t in (0, 1)]
    ac = [_codes(_AC_BITS[t], list(_AC_VALS[t])) for t in (0, 1)]
    quant = [_QL, _QC]
    bits, prev = _Bits(), [0, 0, 0]
    for by in range(0, height, 8):
        for bx in range(0, width, 8):
            ycc = [[], [], []]
            for y in range(8):
                for x in range(8):
                    r, g, b = pixel(min(bx + x, width - 1), min(by + y, height - 1))
                    ycc[0].append(0.299 * r + 0.587 * g + 0.114 * b - 128)
                    ycc[1].append(-0.168736 * r - 0.331264 * g + 0.5 * b)
                    ycc[2].append(0.5 * r - 0.418688 * g - 0.081312 * b)
            for c in range(3):
                t = 0 if c == 0 else 1
                coef = _dct(ycc[c])
                q = [int(round(coef[_ZIGZAG[i]] / quant[t][_ZIGZAG[i]])) for i in range(64)]
                size, value = _magnitude(q[0] - prev[c])
                prev[c] = q[0]
                bits.put(*dc[t][size])
                if size:
                    bits.put(value, size)
                run = 0
                for i in range(1, 64):
                    if q[i] == 0:
                        run += 1
                        continue
                    while run > 15:
                        bits.put(*ac[t][0xF0])
                        run -= 16
                    size, value = _magnitude(q[i])
                    bits.put(*ac[t][(run << 4) | size])
                    bits.put(value, size)
                    run = 0
                if run:
                    bits.put(*ac[t][0x00])
    bits.flush()
    out = bytearray(b"\xff\xd8")
    out += b"\xff\xe0" + struct.pack(">H5sBBBHHBB", 16, b"JFIF\0", 1, 1, 0, 1, 1, 0, 0)
    for t in (0, 1):
        out += b"\xff\xdb" + struct.pack(">HB", 67, t) + bytes(quant[t][_ZIGZAG[i]] for i in range(64))
    out += b"\xff\xc0" + struct.pack(">HBHHB", 17, 8, height, width, 3)
    out += bytes([1, 0x11, 0, 2, 0x11, 1, 3, 0x11, 1])
    for cls, tables, vals in ((0, _DC_BITS, _DC_VALS), (1, _AC_BITS, _AC_VALS)):
        for t in (0, 1):
            v = bytes(vals[t])
            out += b"\xff\xc4" + struct.pack(">HB", 3 + 16 + len(v), (cls << 4) | t)
            out += bytes(tables[t]) + v
    out += b"\xff\xda" + struct.pack(">HB", 12, 3) + bytes([1, 0x00, 2, 0x11, 3, 0x11, 0, 63, 0])
    out += bits.out + b"\xff\xd9"
    with open(path, "wb") as f:
        f.write(out)


# ---------------------------------------------------------------- PNG
def png_bytes(width, height, pixel):
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        for x in range(width):
            raw += bytes(pixel(x, y))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def write_png(path, width, height, pixel):
    with open(path, "wb") as f:
        f.write(png_bytes(width, height, pixel))


# ---------------------------------------------------------------- COLLADA 1.4.1
def write_collada(path, positions, normals, uvs, triangles, texture=None, color=(0.8, 0.8, 0.8),
                  up_axis="Z_UP"):
    """One textured (or coloured) triangle mesh; `texture` a file name beside it, or None.
    `up_axis` is only the tag: ROS tools draw a URDF's COLLADA meshes in their file coordinates
    whatever it says, so published meshes tagged Y_UP hold link-frame (z-up) coordinates."""

    def floats(rows):
        return " ".join("%.6g" % v for row in rows for v in row)

    n = len(positions)
    image = effect_tex = ""
    if texture:
        image = ('<library_images><image id="img"><init_from>%s</init_from></image>'
                 '</library_images>' % texture)
        effect_tex = ('<newparam sid="surf"><surface type="2D"><init_from>img</init_from></surface>'
                      '</newparam><newparam sid="samp"><sampler2D><source>surf</source></sampler2D>'
                      '</newparam>')
        diffuse = '<texture texture="samp" texcoord="UV"/>'
    else:
        diffuse = '<color>%g %g %g 1</color>' % tuple(color)
    idx = " ".join("%d %d %d" % (i, i, i) for tri in triangles for i in tri)
    xml = f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="meter" meter="1"/><up_axis>{up_axis}</up_axis></asset>
{image}
<library_effects><effect id="fx"><profile_COMMON>{effect_tex}<technique sid="t"><lambert>
<diffuse>{diffuse}</diffuse></lambert></technique></profile_COMMON></effect></library_effects>
<library_materials><material id="mat"><instance_effect url="#fx"/></material></library_materials>
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count="{3 * n}">{floats(positions)}</float_array>
<technique_common><accessor source="#pa" count="{n}" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<source id="n"><float_array id="na" count="{3 * n}">{floats(normals)}</float_array>
<technique_common><accessor source="#na" count="{n}" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<source id="t"><float_array id="ta" count="{2 * n}">{floats(uvs)}</float_array>
<technique_common><accessor source="#ta" count="{n}" stride="2"><param name="S" type="float"/>
<param name="T" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles material="m" count="{len(triangles)}"><input semantic="VERTEX" source="#v" offset="0"/>
<input semantic="NORMAL" source="#n" offset="1"/><input semantic="TEXCOORD" source="#t" offset="2" set="0"/>
<p>{idx}</p></triangles></mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="node"><instance_geometry url="#g">
<bind_material><technique_common><instance_material symbol="m" target="#mat">
<bind_vertex_input semantic="UV" input_semantic="TEXCOORD" input_set="0"/>
</instance_material></technique_common></bind_material></instance_geometry></node></visual_scene>
</library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>
"""
    with open(path, "w") as f:
        f.write(xml)


# ---------------------------------------------------------------- glTF 2.0 binary
def write_glb(path, positions, normals, uvs, triangles, png):
    """One mesh whose base-colour texture, a PNG, is stored inside the file."""
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    nor = b"".join(struct.pack("<3f", *n) for n in normals)
    # glTF's v runs down the image; the callers' uvs run up (OBJ, COLLADA).
    tex = b"".join(struct.pack("<2f", u, 1 - v) for u, v in uvs)
    ind = b"".join(struct.pack("<3I", *t) for t in triangles)
    views, blob = [], bytearray()
    for data in (pos, nor, tex, ind, png):
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        blob += data
        while len(blob) % 4:
            blob.append(0)
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    n = len(positions)
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [{"mesh": 0}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                       "indices": 3, "material": 0}]}],
           "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                   "metallicFactor": 0}}],
           "textures": [{"source": 0}], "images": [{"bufferView": 4, "mimeType": "image/png"}],
           "accessors": [
               {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": lo, "max": hi},
               {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
               {"bufferView": 2, "componentType": 5126, "count": n, "type": "VEC2"},
               {"bufferView": 3, "componentType": 5125, "count": 3 * len(triangles), "type": "SCALAR"}],
           "bufferViews": views, "buffers": [{"byteLength": len(blob)}]}
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(blob)))
        f.write(struct.pack("<II", len(js), 0x4E4F534A) + js)
        f.write(struct.pack("<II", len(blob), 0x004E4942) + bytes(blob))


def write_collada_nodes(path, parts, scale=0.01, color=(0.8, 0.8, 0.8), up_axis="Z_UP"):
    """Several meshes in one COLLADA file, one node each, as CAD exports come: `parts` is a
    list of (positions, triangles) in file units, each node's matrix scaling them by `scale`
    (0.01: a file in centimetres)."""

    def floats(rows):
        return " ".join("%.6g" % v for row in rows for v in row)

    geoms, nodes = [], []
    s = scale
    for k, (positions, triangles) in enumerate(parts):
        n = len(positions)
        idx = " ".join("%d" % i for tri in triangles for i in tri)
        geoms.append(f"""<geometry id="g{k}"><mesh>
<source id="p{k}"><float_array id="pa{k}" count="{3 * n}">{floats(positions)}</float_array>
<technique_common><accessor source="#pa{k}" count="{n}" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v{k}"><input semantic="POSITION" source="#p{k}"/></vertices>
<triangles material="m" count="{len(triangles)}"><input semantic="VERTEX" source="#v{k}" offset="0"/>
<p>{idx}</p></triangles></mesh></geometry>""")
        nodes.append(f"""<node id="part{k}"><matrix>{s} 0 0 0 0 {s} 0 0 0 0 {s} 0 0 0 0 1</matrix>
<instance_geometry url="#g{k}"><bind_material><technique_common><instance_material symbol="m"
target="#mat"/></technique_common></bind_material></instance_geometry></node>""")
    xml = f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="meter" meter="1"/><up_axis>{up_axis}</up_axis></asset>
<library_effects><effect id="fx"><profile_COMMON><technique sid="t"><lambert>
<diffuse><color>{color[0]:g} {color[1]:g} {color[2]:g} 1</color></diffuse></lambert></technique>
</profile_COMMON></effect></library_effects>
<library_materials><material id="mat"><instance_effect url="#fx"/></material></library_materials>
<library_geometries>{"".join(geoms)}</library_geometries>
<library_visual_scenes><visual_scene id="s">{"".join(nodes)}</visual_scene>
</library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>
"""
    with open(path, "w") as f:
        f.write(xml)
