#!/usr/bin/env python3
"""Real clients decode every message type the device emits into the values
that went in.

The C++ side (protocol_capture_writer) encodes one packet of every type with
nanopb, frames it as the device does, and writes the values it put in as JSON.
This test then decodes the stream three ways and compares each with that JSON:
  1. Python's protobuf (Debian python3-protobuf), with a link-frame reader
     written here from the README's byte layout (COBS, CRC-32, header);
  2. protoc --decode (Debian protobuf-compiler), its text output parsed back;
  3. `stridecam decode --format json`, also on a damaged copy of the stream,
     which must report the damage and still print every undamaged packet.
Exit 77 (skipped) when python3-protobuf is missing.
"""
import argparse
import json
import os
import subprocess
import sys
import zlib

try:
    from google.protobuf import json_format, text_format
except ImportError:
    print("skipped: python3-protobuf is not installed")
    sys.exit(77)


def cobs_decode(block):
    out = bytearray()
    i = 0
    while i < len(block):
        code = block[i]
        i += 1
        if code == 0 or i + code - 1 > len(block):
            raise ValueError("malformed COBS")
        out += block[i:i + code - 1]
        i += code - 1
        if code != 0xFF and i < len(block):
            out.append(0)
    return bytes(out)


def read_link_frames(stream):
    """Yields (sequence, payload) of every valid frame, per README.md."""
    for block in stream.split(b"\x00"):
        if not block:
            continue
        try:
            raw = cobs_decode(block)
        except ValueError:
            continue
        if len(raw) < 6:
            continue
        body, crc = raw[:-4], int.from_bytes(raw[-4:], "little")
        if zlib.crc32(body) != crc or body[0] != 1:
            continue
        yield body[1], body[2:]


def normalized(value):
    """protobuf's JSON writes 64-bit integers as strings; compare numbers."""
    if isinstance(value, dict):
        return {k: normalized(v) for k, v in value.items()}
    if isinstance(value, list):
        return [normalized(v) for v in value]
    if isinstance(value, str) and value.lstrip("-").isdigit():
        return int(value)
    return value


def as_dict(message):
    return normalized(json_format.MessageToDict(
        message, preserving_proto_field_name=True, including_default_value_fields=True))


def check(label, got, want, failures):
    if got != want:
        failures.append(f"{label}:\n  got  {json.dumps(got, sort_keys=True)}\n"
                        f"  want {json.dumps(want, sort_keys=True)}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--capture-writer", required=True)
    ap.add_argument("--decoder", required=True)
    ap.add_argument("--proto", required=True)
    ap.add_argument("--protoc", required=True)
    ap.add_argument("--work-dir", required=True)
    args = ap.parse_args()
    os.makedirs(args.work_dir, exist_ok=True)
    stream_path = os.path.join(args.work_dir, "fixture.bin")
    expected_path = os.path.join(args.work_dir, "fixture.jsonl")
    subprocess.run([args.capture_writer, "fixture", stream_path, expected_path], check=True)
    proto_dir, proto_name = os.path.split(args.proto)
    subprocess.run([args.protoc, "-I", proto_dir, "--python_out", args.work_dir, args.proto],
                   check=True)
    sys.path.insert(0, args.work_dir)
    import stridecam_link_pb2 as pb  # noqa: E402

    with open(stream_path, "rb") as f:
        stream = f.read()
    with open(expected_path) as f:
        expected = [normalized(json.loads(line)) for line in f]
    frames = list(read_link_frames(stream))
    failures = []
    if len(frames) != len(expected):
        failures.append(f"{len(frames)} frames in the stream, {len(expected)} packets sent")
    if [seq for seq, _ in frames] != [i & 0xFF for i in range(len(frames))]:
        failures.append("sequence numbers are not 0, 1, 2, ...")

    types_seen = set()
    for i, ((header_sequence, payload), want) in enumerate(zip(frames, expected)):
        packet = pb.Packet.FromString(payload)
        types_seen.add(packet.WhichOneof("body"))
        # The link writer appends the full sequence number (Packet field 15);
        # the header byte is its low 8 bits.
        if not packet.HasField("sequence") or packet.sequence != i or \
                header_sequence != packet.sequence & 0xFF:
            failures.append(f"python packet {i}: sequence field {packet.sequence}, "
                            f"header byte {header_sequence}")
        packet.ClearField("sequence")
        check(f"python packet {i}", as_dict(packet), want, failures)

        text = subprocess.run(
            [args.protoc, "-I", proto_dir, "--decode=stridecam.link.Packet", proto_name],
            input=payload, capture_output=True, check=True, cwd=proto_dir).stdout.decode()
        from_protoc = text_format.Parse(text, pb.Packet())
        if from_protoc.sequence != i:
            failures.append(f"protoc packet {i}: sequence {from_protoc.sequence}")
        from_protoc.ClearField("sequence")
        check(f"protoc packet {i}", as_dict(from_protoc), want, failures)

    every_type = {f.name for f in pb.Packet.DESCRIPTOR.oneofs_by_name["body"].fields}
    if types_seen != every_type:
        failures.append(f"fixture lacks message types {sorted(every_type - types_seen)}")

    decoded = subprocess.run([args.decoder, "decode", stream_path, "--format", "json"],
                             capture_output=True, check=True, text=True)
    lines = [json.loads(line) for line in decoded.stdout.splitlines()]
    check("stridecam decode", [normalized(line["packet"]) for line in lines], expected, failures)

    # Damage the second frame: the decoder reports it and prints all the others.
    damaged = bytearray(stream)
    second = stream.index(b"\x00", 1) + 5
    damaged[second] ^= 0x10
    damaged_path = os.path.join(args.work_dir, "fixture-damaged.bin")
    with open(damaged_path, "wb") as f:
        f.write(damaged)
    decoded = subprocess.run([args.decoder, "decode", damaged_path, "--format", "json"],
                             capture_output=True, check=True, text=True)
    got = [normalized(json.loads(line)["packet"]) for line in decoded.stdout.splitlines()]
    check("stridecam decode of a damaged stream", got, expected[:1] + expected[2:], failures)
    if "resynced" not in decoded.stderr or "1 resyncs" not in decoded.stderr:
        failures.append(f"damage not reported: {decoded.stderr!r}")

    if failures:
        print("\n".join(failures))
        return 1
    print(f"{len(expected)} packets, {len(every_type)} message types: python protobuf, "
          f"protoc --decode and stridecam decode all read the values that went in")
    return 0


if __name__ == "__main__":
    sys.exit(main())
