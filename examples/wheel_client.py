#!/usr/bin/env python3
"""A team's own software, in miniature: drives one team by wheel speeds from FIRASim vision.

It speaks only the league's messages (FIRASim Environment and Packet, VSSReferee VSSRef_Command
and VSSRef_Placement) and so works against FIRASim + VSSReferee or `vsss serve` alike. Every
robot runs at the ball with a proportional heading controller; robot 0 keeps to its goal mouth.
Outside GAME_ON it sends zeros; for each restart it sends an empty placement (the referee's
default). Needs Debian's python3-protobuf and the *_pb2.py modules that the build generates
(build/release/python), or: protoc -I app/net/proto --python_out=DIR app/net/proto/*.proto

  /usr/bin/python3 examples/wheel_client.py --team blue --proto build/release/python
"""
import argparse
import math
import select
import socket
import sys
import time

RESTARTS = {"KICKOFF", "PENALTY_KICK", "GOAL_KICK", "FREE_BALL"}
MAX_WHEEL = 40.0  # rad/s: below vsss-bt's 50 rad/s motor limit (sim_config.h)
FIELD_HALF_LENGTH = 0.75  # m (1.50 m field)


def endpoint(text):
    host, _, port = text.rpartition(":")
    return (host or "127.0.0.1", int(port))


def drive_to(robot, x, y, gain=12.0, speed=30.0):
    """Wheel speeds (rad/s) that turn the robot towards (x, y) and drive it there; a robot may
    drive backwards when the target is behind it."""
    angle = math.atan2(y - robot.y, x - robot.x)
    error = math.atan2(math.sin(angle - robot.orientation), math.cos(angle - robot.orientation))
    forward = speed
    if abs(error) > math.pi / 2:  # behind: back up instead of turning round
        forward = -speed
        error = math.atan2(math.sin(error + math.pi), math.cos(error + math.pi))
    distance = math.hypot(x - robot.x, y - robot.y)
    forward *= min(1.0, distance / 0.1) * max(0.0, math.cos(error))
    turn = gain * error
    clamp = lambda w: max(-MAX_WHEEL, min(MAX_WHEEL, w))
    return clamp(forward - turn), clamp(forward + turn)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--team", choices=["blue", "yellow"], required=True)
    ap.add_argument("--proto", required=True, help="folder with the generated *_pb2.py")
    ap.add_argument("--vision", default="127.0.0.1:10002")
    ap.add_argument("--referee", default="127.0.0.1:10003")
    ap.add_argument("--commands", default="127.0.0.1:20011")
    ap.add_argument("--placements", default="127.0.0.1:10004")
    ap.add_argument("--idle-exit", type=float, default=10.0, help="s without a datagram")
    args = ap.parse_args()
    sys.path.insert(0, args.proto)
    try:
        import google.protobuf  # noqa: F401
    except ImportError:
        sys.exit("wheel_client.py: this python3 (%s) has no protobuf module: install Debian's "
                 "python3-protobuf (apt-get install python3-protobuf) and run it with "
                 "/usr/bin/python3, or pip install protobuf" % sys.executable)
    try:
        import packet_pb2
        import vssref_command_pb2
        import vssref_common_pb2
        import vssref_placement_pb2
    except ImportError as e:
        sys.exit("wheel_client.py: %s: --proto %s must hold the *_pb2.py modules the build "
                 "writes (build/release/python), or run: protoc -I app/net/proto "
                 "--python_out=DIR app/net/proto/*.proto" % (e, args.proto))

    yellow = args.team == "yellow"
    vision = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    vision.bind(endpoint(args.vision))
    referee = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    referee.bind(endpoint(args.referee))
    out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    out.bind(("127.0.0.1", 0))
    commands_to, placements_to = endpoint(args.commands), endpoint(args.placements)

    def send_wheels(wheels):
        packet = packet_pb2.Packet()
        for robot_id, (left, right) in enumerate(wheels):
            c = packet.cmd.robot_commands.add()
            c.id, c.yellowteam, c.wheel_left, c.wheel_right = robot_id, yellow, left, right
        data = packet.SerializeToString()
        out.sendto(data, commands_to)
        return data

    foul, half = "HALT", vssref_common_pb2.FIRST_HALF
    last_step, last_sent = None, send_wheels([(0.0, 0.0)] * 3)  # says we are here
    frames, travelled, last_seen = 0, 0.0, {}
    heard = time.monotonic()
    while True:
        ready, _, _ = select.select([vision, referee], [], [], 0.1)
        if not ready:
            if time.monotonic() - heard > args.idle_exit:
                print("wheel_client: nothing heard for %.0f s: leaving" % args.idle_exit)
                break
            if frames == 0:
                last_sent = send_wheels([(0.0, 0.0)] * 3)
            continue
        heard = time.monotonic()
        if referee in ready:
            command = vssref_command_pb2.VSSRef_Command()
            command.ParseFromString(referee.recv(65536))
            foul = vssref_common_pb2.Foul.Name(command.foul)
            half = command.gameHalf
            if foul in RESTARTS:  # no robots: the referee's default placement
                placement = vssref_placement_pb2.VSSRef_Placement()
                placement.world.teamColor = vssref_common_pb2.YELLOW if yellow else vssref_common_pb2.BLUE
                out.sendto(placement.SerializeToString(), placements_to)
            if foul == "HALT" and half == vssref_common_pb2.SECOND_HALF:
                break  # full time
        if vision in ready:
            env = packet_pb2.Environment()
            env.ParseFromString(vision.recv(65536))
            if last_step is not None and env.step <= last_step:
                if env.step == last_step:  # a repeat: the simulator waits for our answer
                    out.sendto(last_sent, commands_to)
                continue
            last_step = env.step
            frames += 1
            robots = {r.robot_id: r for r in (env.frame.robots_yellow if yellow else env.frame.robots_blue)}
            for i, r in robots.items():
                if i in last_seen:
                    travelled += math.hypot(r.x - last_seen[i][0], r.y - last_seen[i][1])
                last_seen[i] = (r.x, r.y)
            # Blue defends -x in the first half; the sides change at half time.
            second = half in (vssref_common_pb2.SECOND_HALF, vssref_common_pb2.OVERTIME_SECOND_HALF)
            own_goal_x = (FIELD_HALF_LENGTH if yellow != second else -FIELD_HALF_LENGTH)
            ball = env.frame.ball
            wheels = []
            for i in range(3):
                if foul != "GAME_ON" or i not in robots:
                    wheels.append((0.0, 0.0))
                elif i == 0:  # the goalkeeper: on its goal line, level with the ball
                    keeper_x = own_goal_x * 0.9
                    wheels.append(drive_to(robots[i], keeper_x, max(-0.2, min(0.2, ball.y))))
                else:  # get behind the ball (on the own-goal side), then push it
                    behind = 0.06 if own_goal_x > 0 else -0.06
                    target_x = ball.x + behind if abs(robots[i].x - own_goal_x) > abs(ball.x - own_goal_x) else ball.x
                    wheels.append(drive_to(robots[i], target_x, ball.y))
            last_sent = send_wheels(wheels)
    print("wheel_client: %d frames, robots travelled %.1f m" % (frames, travelled))


if __name__ == "__main__":
    main()
