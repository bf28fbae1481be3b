#!/usr/bin/python3
"""A robot computer's loop against `wbtune serve`, with wbtune's own MuJoCo rollout playing the
robot (`wbtune play-trial`): create a study, ask for each trial's reference, run it, tell its log,
until the study is done; then print the summary. Only Python's standard library, so it shows
what a YARP or ROS 2 bridge would do: replace play() by the robot's own run of the reference.

    serve_robot.py --server http://127.0.0.1:8750 --scenario SCENARIO.yaml --study NAME [--wbtune PATH]
                   [--token-file FILE] [--max-trials N]
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import urllib.error
import urllib.request


class Server:
    def __init__(self, url, token):
        self.url = url.rstrip("/")
        self.token = token

    def request(self, method, path, body=None, content_type="application/json"):
        data = None
        if body is not None:
            data = body.encode() if isinstance(body, str) else json.dumps(body).encode()
        req = urllib.request.Request(self.url + path, data=data, method=method)
        if data is not None:
            req.add_header("Content-Type", content_type)
        if self.token:
            req.add_header("Authorization", "Bearer " + self.token)
        try:
            with urllib.request.urlopen(req, timeout=3600) as answer:
                return answer.status, json.loads(answer.read() or b"{}")
        except urllib.error.HTTPError as refused:
            return refused.code, json.loads(refused.read() or b"{}")


def play(wbtune, reference, folder):
    """Runs the trial: here wbtune's own rollout; on a robot, the robot's loop. Returns (log, qpos) CSV texts."""
    ref_file = folder / "reference.json"
    ref_file.write_text(json.dumps(reference))
    log, qpos = folder / "log.csv", folder / "qpos.csv"
    subprocess.run([wbtune, "play-trial", str(ref_file), "--log", str(log), "--qpos", str(qpos)], check=True,
                   stdout=subprocess.DEVNULL)
    return log.read_text(), qpos.read_text()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--server", default="http://127.0.0.1:8750")
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--study", required=True)
    parser.add_argument("--wbtune", default=os.environ.get("WBTUNE", "wbtune"))
    parser.add_argument("--token-file")
    parser.add_argument("--max-trials", type=int)
    args = parser.parse_args()
    token = pathlib.Path(args.token_file).read_text().splitlines()[0] if args.token_file else os.environ.get("WBTUNE_SERVE_TOKEN")
    server = Server(args.server, token)
    spec = {"name": args.study, "scenario": str(pathlib.Path(args.scenario).resolve())}
    if args.max_trials:
        spec["max_trials"] = args.max_trials
    status, answer = server.request("POST", "/studies", spec)
    if status == 409:
        print(f"study {args.study} exists: continuing it")
    elif status != 201:
        sys.exit(f"serve_robot: cannot create the study: {answer.get('error', answer)}")
    with tempfile.TemporaryDirectory() as scratch:
        while True:
            status, asked = server.request("POST", f"/studies/{args.study}/ask?wait=60")
            if status == 202:
                continue
            if status != 200:
                sys.exit(f"serve_robot: ask refused ({status}): {asked.get('error', asked)}")
            if asked.get("done"):
                summary = asked["summary"]
                print(f"done after {summary['trials']} trials; best trial {summary['optimized']['trial']}, "
                      f"success {summary['optimized']['success']}")
                return
            log, qpos = play(args.wbtune, asked["reference"], pathlib.Path(scratch))
            status, verdict = server.request("POST", asked["tell"], {"log": log, "qpos": qpos})
            if status == 200:
                outcome = verdict["outcome"]
                print(f"trial {asked['trial']}: {'success' if outcome['success'] else 'failure'}, "
                      f"goal error {outcome['goal_error_m']}")
            else:
                print(f"trial {asked['trial']}: log refused ({status}): {verdict.get('error')}", file=sys.stderr)


if __name__ == "__main__":
    main()
