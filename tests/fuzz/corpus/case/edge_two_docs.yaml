name: a
---
name: b
...
