# sshd.bash - a throw-away OpenSSH server on the loopback for tests that
# need remote hosts (sourced): its own host key, a client key of its own in
# $TMP, its own port, listening on 127.0.0.1 and 127.0.0.2 (two "hosts" for
# GNU Parallel), key login for the current user only.  sshd_start exits 77
# (skip) when openssh-server is not installed or the server cannot start;
# the trap set here stops it.  Sets SSH_OPTS (client options) and SSH_PORT.
sshd_start() {
	local sshd=/usr/sbin/sshd
	[ -x "$sshd" ] || { echo "openssh-server is not installed (scripts/setup)"; exit 77; }
	command -v ssh-keygen >/dev/null || { echo "ssh-keygen is not installed (scripts/setup)"; exit 77; }
	# sshd refuses to start without its privilege-separation directory
	if [ ! -d /run/sshd ]; then
		if [ "$(id -u)" = 0 ]; then mkdir -p -m 755 /run/sshd
		else echo "/run/sshd is missing and this is not root (sshd needs it)"; exit 77; fi
	fi
	local d=$TMP/sshd
	mkdir -p "$d" && chmod 700 "$d"
	ssh-keygen -q -t ed25519 -N '' -f "$d/host_key" -C iface-test-host >/dev/null
	ssh-keygen -q -t ed25519 -N '' -f "$d/id" -C iface-test-client >/dev/null
	cp "$d/id.pub" "$d/authorized_keys"
	chmod 600 "$d/authorized_keys"
	local try
	for try in 1 2 3 4 5; do
		SSH_PORT=$((20000 + RANDOM % 30000))
		cat >"$d/sshd_config" <<CONF
Port $SSH_PORT
ListenAddress 127.0.0.1
ListenAddress 127.0.0.2
HostKey $d/host_key
PidFile $d/sshd.pid
AuthorizedKeysFile $d/authorized_keys
AllowUsers $(id -un)
PubkeyAuthentication yes
PasswordAuthentication no
KbdInteractiveAuthentication no
PermitRootLogin prohibit-password
UsePAM no
StrictModes no
# bash reads ~/.bashrc for every command over ssh (shell level 1): the
# user's start-up files are no part of this test, and can cost seconds
SetEnv SHLVL=1
LogLevel ERROR
CONF
		"$sshd" -D -e -f "$d/sshd_config" 2>"$d/log" &
		SSHD_PID=$!
		trap 'kill "$SSHD_PID" 2>/dev/null; wait "$SSHD_PID" 2>/dev/null' EXIT
		SSH_OPTS="-p $SSH_PORT -i $d/id -o IdentitiesOnly=yes -o BatchMode=yes -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null -o LogLevel=ERROR -o ConnectTimeout=10"
		local i
		for i in $(seq 1 50); do
			# shellcheck disable=SC2086
			if ssh $SSH_OPTS "$(id -un)@127.0.0.1" true 2>/dev/null; then return 0; fi
			kill -0 "$SSHD_PID" 2>/dev/null || break
			sleep 0.1
		done
		kill "$SSHD_PID" 2>/dev/null; wait "$SSHD_PID" 2>/dev/null
	done
	echo "sshd did not start: $(tail -n 1 "$d/log")"
	exit 77
}
