# Offices of office.yaml, world frame, metres. box: [x_min, y_min, x_max, y_max]
# of the room's free interior; door: centre of the 0.9 m doorway in the
# corridor wall; screen: the partition inside the door. corridor: the free
# box of the corridor.
map: office.yaml
corridor: [0.100, 4.150, 23.900, 6.150]
door_width: 0.9
rooms:
  - {name: A, side: north, box: [0.100, 6.300, 3.900, 10.300], door: [2.000, 6.225], screen: [1.000, 7.200, 3.000, 7.350]}
  - {name: B, side: north, box: [4.100, 6.300, 7.900, 10.300], door: [6.000, 6.225], screen: [5.000, 7.200, 7.000, 7.350]}
  - {name: C, side: north, box: [8.100, 6.300, 11.900, 10.300], door: [10.000, 6.225], screen: [9.000, 7.200, 11.000, 7.350]}
  - {name: D, side: north, box: [12.100, 6.300, 15.900, 10.300], door: [14.000, 6.225], screen: [13.000, 7.200, 15.000, 7.350]}
  - {name: E, side: north, box: [16.100, 6.300, 19.900, 10.300], door: [18.000, 6.225], screen: [17.000, 7.200, 19.000, 7.350]}
  - {name: F, side: north, box: [20.100, 6.300, 23.900, 10.300], door: [22.000, 6.225], screen: [21.000, 7.200, 23.000, 7.350]}
  - {name: G, side: south, box: [0.100, 0.000, 3.900, 4.000], door: [2.000, 4.075], screen: [1.000, 2.950, 3.000, 3.100]}
  - {name: H, side: south, box: [4.100, 0.000, 7.900, 4.000], door: [6.000, 4.075], screen: [5.000, 2.950, 7.000, 3.100]}
  - {name: I, side: south, box: [8.100, 0.000, 11.900, 4.000], door: [10.000, 4.075], screen: [9.000, 2.950, 11.000, 3.100]}
  - {name: J, side: south, box: [12.100, 0.000, 15.900, 4.000], door: [14.000, 4.075], screen: [13.000, 2.950, 15.000, 3.100]}
  - {name: K, side: south, box: [16.100, 0.000, 19.900, 4.000], door: [18.000, 4.075], screen: [17.000, 2.950, 19.000, 3.100]}
  - {name: L, side: south, box: [20.100, 0.000, 23.900, 4.000], door: [22.000, 4.075], screen: [21.000, 2.950, 23.000, 3.100]}
