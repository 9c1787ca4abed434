#!/usr/bin/env bash
# Installs stridecam as a service on Raspberry Pi OS (Bookworm) / Debian 12
# arm64, on the board itself:
#
#   sudo board/install.sh [path/to/stridecam]
#
# The binary defaults to build/host/app/stridecam (built natively on the
# board with `cmake --preset host && cmake --build --preset host`) or
# build/aarch64/app/stridecam (cross-built). Idempotent: re-running updates
# the binary and unit and keeps an edited /etc/stridecam/stridecam.conf.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "$(id -u)" -ne 0 ]; then
  echo "install.sh: run as root (sudo $0)" >&2
  exit 1
fi
if [ "$(dpkg --print-architecture)" != arm64 ]; then
  echo "install.sh: this installs onto the board (arm64); this machine is $(dpkg --print-architecture)" >&2
  exit 1
fi

binary=${1:-}
if [ -z "$binary" ]; then
  for candidate in build/host/app/stridecam build/aarch64/app/stridecam; do
    if [ -x "$candidate" ]; then binary=$candidate; break; fi
  done
fi
if [ -z "$binary" ] || [ ! -x "$binary" ]; then
  echo "install.sh: no stridecam binary found; build it first or pass its path" >&2
  exit 1
fi

echo "install.sh: runtime packages"
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  libcamera0.0.3 libgpiod2 libopencv-core406 libopencv-imgproc406 libopencv-video406 \
  >/dev/null || echo "install.sh: warning: some runtime packages could not be installed" >&2

echo "install.sh: user 'stridecam' (groups video, gpio, dialout)"
for group in video gpio dialout; do
  getent group "$group" >/dev/null || groupadd --system "$group"
done
if ! id stridecam >/dev/null 2>&1; then
  useradd --system --home-dir /var/lib/stridecam --no-create-home \
          --shell /usr/sbin/nologin --user-group stridecam
fi
usermod -a -G video,gpio,dialout stridecam

echo "install.sh: files"
install -D -m 0755 "$binary" /usr/local/bin/stridecam
install -d -m 0755 /etc/stridecam
if [ ! -f /etc/stridecam/stridecam.conf ]; then
  install -m 0644 board/stridecam.conf /etc/stridecam/stridecam.conf
else
  install -m 0644 board/stridecam.conf /etc/stridecam/stridecam.conf.default
  echo "install.sh: kept /etc/stridecam/stridecam.conf (new defaults in stridecam.conf.default)"
fi
install -d -m 0750 -o stridecam -g stridecam /var/lib/stridecam /var/lib/stridecam/sessions
install -D -m 0644 board/systemd/stridecam.service /etc/systemd/system/stridecam.service
install -D -m 0644 README.md /usr/local/share/doc/stridecam/README.md

# The header UART (GPIO 14/15) must be a plain serial port, not a login console.
config_txt=/boot/firmware/config.txt
[ -f "$config_txt" ] || config_txt=/boot/config.txt
if [ -f "$config_txt" ] && ! grep -q '^enable_uart=1' "$config_txt"; then
  echo "enable_uart=1" >>"$config_txt"
  echo "install.sh: added enable_uart=1 to $config_txt (reboot needed)"
fi
for cmdline in /boot/firmware/cmdline.txt /boot/cmdline.txt; do
  if [ -f "$cmdline" ] && grep -q 'console=serial0' "$cmdline"; then
    sed -i 's/console=serial0,[0-9]* //' "$cmdline"
    echo "install.sh: removed the serial console from $cmdline (reboot needed)"
  fi
done
if systemctl is-enabled serial-getty@ttyAMA0.service >/dev/null 2>&1; then
  systemctl disable --now serial-getty@ttyAMA0.service || true
fi

systemctl daemon-reload
systemctl enable stridecam.service
systemctl restart stridecam.service || true
echo "install.sh: done. Check it with: systemctl status stridecam; journalctl -u stridecam -f"
echo "install.sh: first time on this board? run: sudo -u stridecam /usr/local/bin/stridecam devices"
