# expect: :2:1: <top level>: missing required key 'course'
name: no_course
terrain: {min: [-10, -10], max: [10, 10]}
