# extends names a device: refused before it is opened (reading /dev/zero had never ended).
# expect: extends_device.yaml:3:10: error: extends: cannot read file '/dev/zero': not a regular file
extends: /dev/zero
