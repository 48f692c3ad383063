# robots
