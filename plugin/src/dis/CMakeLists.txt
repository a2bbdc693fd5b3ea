# avalon_dis: DIS 7 networking (Entity State PDUs, dead reckoning, UDP).
