#!/usr/bin/env python3
"""A robot-side client of graspd's API (docs/api.md), with the Python standard library only.

    from graspd_client import Graspd
    daemon = Graspd("http://127.0.0.1:8080")
    answer = daemon.select(dataset="bracket", object_pose=[0.5, 0, 0.02, 0, 0, 0, 1],
                           tcp_pose=[0.4, 0.1, 0.4, 1, 0, 0, 0])
    best = answer["best"]          # pose in the world, approach pose, gripper data

Run as a script for a status line, a selection, or a latency measurement:

    graspd_client.py --url http://127.0.0.1:8080 status
    graspd_client.py select --dataset-file session/dataset.yaml --object-pose 0.5 0 0.02 0 0 0 1
    graspd_client.py measure --dataset-file session/dataset.yaml --object-pose 0.5 0 0.02 0 0 0 1 --count 200
"""
import argparse
import json
import statistics
import sys
import time
import urllib.error
import urllib.request


class GraspdError(Exception):
    """A request graspd refused: the HTTP status, the message and the field it names."""

    def __init__(self, status, message, field=""):
        super().__init__(f"{status}: {message}" + (f" (field {field})" if field else ""))
        self.status, self.message, self.field = status, message, field


class Graspd:
    def __init__(self, url="http://127.0.0.1:8080", token="", timeout=10.0):
        self.url, self.token, self.timeout = url.rstrip("/"), token, timeout

    def _call(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.url + path, data=data, method=method)
        request.add_header("Content-Type", "application/json")
        if self.token:
            request.add_header("Authorization", "Bearer " + self.token)
        try:
            with urllib.request.urlopen(request, timeout=self.timeout) as response:
                return json.loads(response.read())
        except urllib.error.HTTPError as e:
            detail = json.loads(e.read() or b"{}")
            raise GraspdError(e.code, detail.get("error", e.reason), detail.get("field", "")) from None

    def status(self):
        return self._call("GET", "/status")

    def grasps(self):
        return self._call("GET", "/grasps")["grasps"]

    def delete_last(self):
        return self._call("POST", "/grasps/delete-last", {})

    def export(self):
        return self._call("POST", "/export", {})

    def preload(self, name, file):
        return self._call("POST", "/datasets", {"name": name, "file": file})

    def select(self, object_pose, tcp_pose=None, dataset=None, dataset_file=None, cascade=None, frames=None,
               top_k=1):
        body = {"object_pose": list(object_pose), "top_k": top_k}
        if tcp_pose is not None:
            body["tcp_pose"] = list(tcp_pose)
        if dataset is not None:
            body["dataset"] = dataset
        if dataset_file is not None:
            body["dataset_file"] = dataset_file
        if cascade is not None:
            body["cascade"] = cascade
        if frames is not None:
            body["frames"] = frames
        return self._call("POST", "/select", body)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--url", default="http://127.0.0.1:8080")
    parser.add_argument("--token", default="")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("status")
    for name in ("select", "measure"):
        p = sub.add_parser(name)
        p.add_argument("--dataset")
        p.add_argument("--dataset-file")
        p.add_argument("--cascade")
        p.add_argument("--object-pose", nargs=7, type=float, required=True)
        p.add_argument("--tcp-pose", nargs=7, type=float)
        if name == "measure":
            p.add_argument("--count", type=int, default=100)
    args = parser.parse_args()
    daemon = Graspd(args.url, args.token)
    try:
        if args.command == "status":
            print(json.dumps(daemon.status(), indent=2))
            return 0
        request = dict(object_pose=args.object_pose, tcp_pose=args.tcp_pose, dataset=args.dataset,
                       dataset_file=args.dataset_file, cascade=args.cascade)
        if args.command == "select":
            print(json.dumps(daemon.select(**request), indent=2))
            return 0
        daemon.select(**request)  # warm: the first request reads the file
        total, server = [], []
        for _ in range(args.count):
            start = time.perf_counter()
            answer = daemon.select(**request)
            total.append((time.perf_counter() - start) * 1000.0)
            server.append(answer["server_ms"])
        q = lambda values, f: sorted(values)[min(len(values) - 1, int(f * len(values)))]
        print(f"{args.count} selections over HTTP: median {statistics.median(total):.2f} ms, "
              f"p95 {q(total, 0.95):.2f} ms; inside graspd (the selection itself): median "
              f"{statistics.median(server):.2f} ms; HTTP and JSON add "
              f"{statistics.median(total) / max(statistics.median(server), 1e-9):.1f}x")
        return 0
    except GraspdError as e:
        print(f"graspd refused: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"cannot reach graspd at {args.url}: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
