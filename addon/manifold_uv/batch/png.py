"""PNG text chunks: Cycles writes its render times into every PNG it saves (tEXt
"cycles.ViewLayer.render_time" and others, whatever the stamp settings say), which would
make two renders of the same scene differ. strip_text drops the text chunks and keeps the
image bytes as they are. No bpy."""
import struct
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"
TEXT_CHUNKS = (b"tEXt", b"zTXt", b"iTXt", b"tIME")


def chunks(data):
    """[(type, payload)] of the PNG bytes `data`; raises ValueError for a damaged file."""
    if not data.startswith(SIGNATURE):
        raise ValueError("not a PNG file (bad signature)")
    out, offset = [], len(SIGNATURE)
    while offset < len(data):
        if offset + 8 > len(data):
            raise ValueError(f"PNG chunk header cut off at byte {offset}")
        length, kind = struct.unpack_from(">I4s", data, offset)
        end = offset + 12 + length
        if end > len(data):
            raise ValueError(f"PNG chunk {kind!r} at byte {offset} runs past the end")
        payload = data[offset + 8:offset + 8 + length]
        (crc,) = struct.unpack_from(">I", data, offset + 8 + length)
        if zlib.crc32(kind + payload) != crc:
            raise ValueError(f"PNG chunk {kind!r} at byte {offset} has a bad CRC")
        out.append((kind, payload))
        offset = end
    if not out or out[-1][0] != b"IEND":
        raise ValueError("PNG file has no IEND chunk")
    return out


def encode(chunk_list):
    """PNG bytes of [(type, payload)]."""
    parts = [SIGNATURE]
    for kind, payload in chunk_list:
        parts.append(struct.pack(">I4s", len(payload), kind) + payload +
                     struct.pack(">I", zlib.crc32(kind + payload)))
    return b"".join(parts)


def size(data):
    """(width, height) from the IHDR chunk of the PNG bytes `data`."""
    kind, payload = chunks(data)[0]
    if kind != b"IHDR":
        raise ValueError("PNG file does not start with IHDR")
    return struct.unpack(">II", payload[:8])


def strip_text(path):
    """Rewrites the PNG file `path` without its text and time chunks."""
    with open(path, "rb") as f:
        data = f.read()
    kept = [(kind, payload) for kind, payload in chunks(data) if kind not in TEXT_CHUNKS]
    with open(path, "wb") as f:
        f.write(encode(kept))
