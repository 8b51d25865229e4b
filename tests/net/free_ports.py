"""Prints N UDP ports on 127.0.0.1 that nobody holds now (the kernel's picks), for the network
tests: each test takes its own, so ctest -j2 runs never collide."""
import socket
import sys

socks = []
for _ in range(int(sys.argv[1])):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    socks.append(s)
print(" ".join(str(s.getsockname()[1]) for s in socks))
