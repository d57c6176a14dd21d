# Room names that are not UTF-8 or hold a terminal escape, and two rooms of one name.
rooms:
  - {id: 1, name: "\e]0;x\a", room_center: {position: {x: 1, y: 1}}}
  - {id: 2, name: "À¯", room_center: {position: {x: 1, y: 1}}}
  - {id: 3, name: "\xff\uFFFE", room_center: {position: {x: 1, y: 1}}}
