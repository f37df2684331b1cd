#!/usr/bin/env python3
"""Views per second rendered from Python by 1 thread and by 4 threads at once (emnav.Renderer
releases the GIL while it renders, so threads overlap on the cores), each thread with its own
single-threaded renderer, over the nodes of a graph.
   PYTHONPATH=build/python /usr/bin/python3 tools/python/bench_render_threads.py MESH GRAPH_JSON
       [--size 640x480] [--views 48]"""
import argparse
import threading
import time

import emnav

ap = argparse.ArgumentParser()
ap.add_argument("mesh")
ap.add_argument("graph", help="a <scan>_connectivity.json of the mesh (camera positions)")
ap.add_argument("--size", default="640x480")
ap.add_argument("--views", type=int, default=48, help="views per thread")
args = ap.parse_args()
w, h = (int(v) for v in args.size.split("x"))

scene = emnav.load_scene(args.mesh)
graph = emnav.load_graph(args.graph)
positions = [graph.position(i) for i in graph.ids]


def work(renderer, n, offset):
    for k in range(n):
        renderer.render(positions[(offset + k) % len(positions)], heading=0.5 * k, width=w, height=h,
                        outputs="rgb,depth")


def rate(threads):
    renderers = [emnav.Renderer(scene, threads=1) for _ in range(threads)]
    work(renderers[0], 2, 0)  # warm-up (Embree's BVH is built on the first view)
    ts = [threading.Thread(target=work, args=(renderers[i], args.views, 7 * i)) for i in range(threads)]
    t0 = time.perf_counter()
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    return threads * args.views / (time.perf_counter() - t0)


one = rate(1)
four = rate(4)
print(f"emnav.Renderer.render {w}x{h} rgb+depth: 1 thread {one:.1f} views/s, 4 threads {four:.1f} views/s, "
      f"ratio {four / one:.2f}x")
