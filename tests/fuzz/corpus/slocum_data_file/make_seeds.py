#!/usr/bin/python3
"""Writes the slocum_data_file fuzz seeds: small Dinkum binary files made
here (never a copy of a real glider's file): little- and big-endian, plain
and LZ4 (one literal-only block), with new values, re-reported values and
an 'X' end tag. The first byte of each seed tells the target plain (0) or
compressed (1)."""
import struct

def dinkum(order):
    sensors = [(4, 'm_depth', 'm'), (8, 'm_present_time', 'timestamp'), (1, 'x_dr_state', 'enum'), (2, 'm_short', 'nodim')]
    head = ('dbd_label:    DBD(dinkum_binary_data)file\nencoding_ver:    5\nnum_ascii_tags:    8\n'
            'total_num_sensors:    5\nsensors_per_cycle:    4\nstate_bytes_per_cycle:    1\n'
            'sensor_list_crc:    00000000\nsensor_list_factored:    0\n')
    head += ''.join('s: T %4d %4d %d %s %s\n' % (k, k, b, n, u) for k, (b, n, u) in enumerate(sensors))
    head += 's: F    4   -1 4 m_unused nodim\n'
    out = head.encode() + b'sa' + struct.pack(order + 'hfd', 0x1234, 123.456, 123456789.12345)
    out += b'd' + bytes([0b10101010]) + struct.pack(order + 'fdbh', 12.5, 1.5e9, 3, -7)
    out += b'd' + bytes([0b01100100]) + struct.pack(order + 'd', 1.5e9 + 4)
    return out + b'X'

def lz4_literal_block(data):
    n = len(data)
    if n < 15:
        return bytes([n << 4]) + data
    extra, rest = b'', n - 15
    while rest >= 255:
        extra += b'\xff'; rest -= 255
    return bytes([0xF0]) + extra + bytes([rest]) + data

for name, order in (('little_endian', '<'), ('big_endian', '>')):
    plain = dinkum(order)
    open(name + '.seed', 'wb').write(b'\x00' + plain)
    block = lz4_literal_block(plain)
    open(name + '_compressed.seed', 'wb').write(b'\x01' + struct.pack('>H', len(block)) + block)
