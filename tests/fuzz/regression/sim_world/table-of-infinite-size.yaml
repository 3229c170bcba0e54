name: seed
floor: true
objects:
  - {type: table, name: t, center: [2, 2], size: [1.2,.inf], height: 0.75}
%  - {tyt_time: 2.0, ping_pong: trur}
