"""Pictures for the e2e scripts, in plain Python (no imaging modules on the test machines).

As a module: read(path) -> (w, h, rows), rows[y][x] an (r, g, b) tuple of an 8-bit RGB or RGBA PNG;
xwd(path, w, h) -> rows of the top-left w x h of an Xvfb screen file.
As a program:
  png.py info PNG            "W H FRACTION": size and the fraction of pixels unlike the top-left one
  png.py compare PNG GOLDEN  fraction of pixels within 16 per channel of the golden ("0.0 size" on a size mismatch)
  png.py fg PNG              fraction of pixels more than 24 from the top-left one
  png.py size PNG            "W H"
  png.py iou PNG PNG         overlap (intersection over union) of the two pictures' foregrounds
  png.py iou-xwd XWD PNG     the same, of an Xvfb screen's top-left corner (the PNG's size) and a PNG
"""
import struct
import sys
import zlib


def read(path):
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise SystemExit(path + ': not a PNG')
    pos, idat, w, h, ctype = 8, b'', 0, 0, 0
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
            if depth != 8 or ctype not in (2, 6):
                raise SystemExit(path + ': only 8-bit RGB/RGBA handled')
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    bpp = 3 if ctype == 2 else 4
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):  # undo the row filters (PNG spec, section 9)
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(w)])
        prev = line
    return w, h, rows


def xwd(path, w, h):  # 32 bits per pixel, least significant byte first
    d = open(path, 'rb').read()
    head = struct.unpack('>25I', d[:100])
    start, stride = head[0] + 12 * head[19], head[12]
    return [[(d[start + y * stride + 4 * x + 2], d[start + y * stride + 4 * x + 1], d[start + y * stride + 4 * x])
             for x in range(w)] for y in range(h)]


def mask(rows, tolerance=24):
    bg = rows[0][0]
    return [[max(abs(a - b) for a, b in zip(p, bg)) > tolerance for p in row] for row in rows]


def iou(a, b):
    ma, mb = mask(a), mask(b)
    both = sum(x and y for ra, rb in zip(ma, mb) for x, y in zip(ra, rb))
    either = sum(x or y for ra, rb in zip(ma, mb) for x, y in zip(ra, rb))
    return both / float(max(either, 1))


def main(argv):
    cmd = argv[1]
    if cmd == 'info':
        w, h, rows = read(argv[2])
        bg = rows[0][0]
        other = sum(1 for r in rows for p in r if p != bg)
        print(w, h, '%.4f' % (other / float(w * h)))
    elif cmd == 'compare':
        w, h, rows = read(argv[2])
        gw, gh, grows = read(argv[3])
        if (gw, gh) != (w, h):
            print('0.0 size')
            return
        ok = sum(1 for y in range(h) for x in range(w)
                 if max(abs(a - b) for a, b in zip(rows[y][x], grows[y][x])) <= 16)
        print('%.4f' % (ok / float(w * h)))
    elif cmd == 'fg':
        m = mask(read(argv[2])[2])
        print('%.4f' % (sum(map(sum, m)) / float(len(m) * len(m[0]))))
    elif cmd == 'size':
        w, h, _ = read(argv[2])
        print(w, h)
    elif cmd == 'iou':
        print('%.4f' % iou(read(argv[2])[2], read(argv[3])[2]))
    elif cmd == 'iou-xwd':
        w, h, rows = read(argv[3])
        print('%.4f' % iou(xwd(argv[2], w, h), rows))
    else:
        raise SystemExit('png.py: unknown command ' + cmd)


if __name__ == '__main__':
    main(sys.argv)
