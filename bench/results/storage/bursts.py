# bursts.py STRACE_LOG [GAP_S]: bytes written per checkpoint (bursts of write syscalls
# separated by more than GAP_S seconds), from `strace -f -tt -e trace=write,pwrite64`.
import re, sys
gap = float(sys.argv[2]) if len(sys.argv) > 2 else 0.2
pat = re.compile(r'^\d+\s+(\d+):(\d+):(\d+\.\d+)\s+(write|pwrite64|pwritev)\((\d+),.*=\s+(-?\d+)')
bursts, last = [], None
for line in open(sys.argv[1], errors='replace'):
    m = pat.match(line)
    if not m or int(m.group(5)) <= 2: continue   # only file writes, not stdout/stderr
    t = int(m.group(1)) * 3600 + int(m.group(2)) * 60 + float(m.group(3))
    n = max(0, int(m.group(6)))
    if last is None or t - last > gap: bursts.append([t, 0, 0, t])
    bursts[-1][1] += n; bursts[-1][2] += 1; bursts[-1][3] = t
    last = t
for i, (t, n, c, te) in enumerate(bursts):
    print(f"{i+1:4d} {n:12d} bytes {c:6d} calls {te - t:8.4f} s")
print("total", sum(b[1] for b in bursts), "bursts", len(bursts))
