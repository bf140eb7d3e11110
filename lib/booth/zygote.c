/* zygote.c - the loaded process the booth's workers are forked from
 * (zygote.h). */
#include "booth/zygote.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "booth/pipeline.h"
#include "render/character_load.h"
#include "util/die.h"

static void load_everything(struct booth_loaded *l, const struct booth_config *c)
{
	memset(l, 0, sizeof *l);
	l->config = c;
	for (int i = 0; i < c->nlines; i++)
		booth_check_line(c->lines[i], c->lines_path, i + 1);
	booth_models_load(&l->models);
	for (int i = 0; i < c->ncharacters; i++) {
		character_load(&l->characters[i], c->characters[i]);
		model_build(&l->meshes[i], &l->characters[i]);
	}
}

/* A job and its three descriptors, or false at the end of the socket. */
static bool receive_job(int sock, struct booth_job *job, int fds[3])
{
	char control[CMSG_SPACE(3 * sizeof(int))];
	struct iovec iov = { job, sizeof *job };
	struct msghdr msg = { 0 };
	msg.msg_iov = &iov;
	msg.msg_iovlen = 1;
	msg.msg_control = control;
	msg.msg_controllen = sizeof control;
	ssize_t n;
	while ((n = recvmsg(sock, &msg, MSG_CMSG_CLOEXEC)) < 0 && errno == EINTR)
		;
	if (n <= 0)
		return false;
	struct cmsghdr *cm = CMSG_FIRSTHDR(&msg);
	if (n != sizeof *job || !cm || cm->cmsg_type != SCM_RIGHTS || cm->cmsg_len != CMSG_LEN(3 * sizeof(int))) {
		if (cm && cm->cmsg_type == SCM_RIGHTS)   /* not ours: drop what came */
			for (size_t i = 0; i < (cm->cmsg_len - CMSG_LEN(0)) / sizeof(int); i++)
				close(((int *)CMSG_DATA(cm))[i]);
		fds[0] = fds[1] = fds[2] = -1;
		return true;
	}
	memcpy(fds, CMSG_DATA(cm), 3 * sizeof(int));
	return true;
}

static _Noreturn void zygote_main(int sock, int ready_fd, const struct booth_config *c)
{
	static struct booth_loaded loaded;
	prctl(PR_SET_PDEATHSIG, SIGTERM);
	signal(SIGINT, SIG_IGN);       /* a Ctrl-C is the server's to handle */
	load_everything(&loaded, c);
	if (write(ready_fd, "1", 1) != 1)
		exit(1);
	close(ready_fd);
	signal(SIGCHLD, SIG_IGN);      /* workers are reaped by the system */
	struct booth_job job;
	int fds[3];
	while (receive_job(sock, &job, fds)) {
		if (fds[0] < 0)
			continue;
		pid_t pid = fork();
		if (pid == 0) {
			close(sock);
			prctl(PR_SET_PDEATHSIG, SIGKILL);
			signal(SIGCHLD, SIG_DFL);   /* the worker waits for its FFmpeg */
			signal(SIGINT, SIG_DFL);
			for (int i = 0; i < 3; i++)
				if (dup2(fds[i], i) < 0)
					_exit(1);
			for (int i = 0; i < 3; i++)
				if (fds[i] > 2)
					close(fds[i]);
			booth_worker_run(&loaded, &job);
		}
		for (int i = 0; i < 3; i++)
			close(fds[i]);
	}
	exit(0);
}

void booth_zygote_start(struct booth_zygote *z, const struct booth_config *c)
{
	int sv[2], ready[2];
	if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv) < 0 || pipe2(ready, O_CLOEXEC) < 0)
		die_errno("cannot start the booth's worker process");
	fflush(NULL);
	pid_t pid = fork();
	if (pid < 0)
		die_errno("cannot start the booth's worker process");
	if (pid == 0) {
		close(sv[0]);
		close(ready[0]);
		zygote_main(sv[1], ready[1], c);
	}
	close(sv[1]);
	close(ready[1]);
	char ok;
	ssize_t n;
	while ((n = read(ready[0], &ok, 1)) < 0 && errno == EINTR)
		;
	close(ready[0]);
	if (n != 1) {
		int status = 0;
		waitpid(pid, &status, 0);
		/* its message is on our standard error already */
		exit(WIFEXITED(status) && WEXITSTATUS(status) ? WEXITSTATUS(status) : 1);
	}
	z->pid = pid;
	z->sock = sv[0];
	pthread_mutex_init(&z->lock, NULL);
}

static bool pipe_pair(int fds[2])
{
	return pipe2(fds, O_CLOEXEC) == 0;
}

bool booth_zygote_spawn(struct booth_zygote *z, const struct booth_job *job, struct booth_worker_pipes *p)
{
	int go[2], body[2], events[2];
	if (!pipe_pair(go))
		return false;
	if (!pipe_pair(body)) {
		close(go[0]), close(go[1]);
		return false;
	}
	if (!pipe_pair(events)) {
		close(go[0]), close(go[1]), close(body[0]), close(body[1]);
		return false;
	}
	int theirs[3] = { go[0], body[1], events[1] };
	char control[CMSG_SPACE(sizeof theirs)];
	memset(control, 0, sizeof control);
	struct iovec iov = { (void *)job, sizeof *job };
	struct msghdr msg = { 0 };
	msg.msg_iov = &iov;
	msg.msg_iovlen = 1;
	msg.msg_control = control;
	msg.msg_controllen = sizeof control;
	struct cmsghdr *cm = CMSG_FIRSTHDR(&msg);
	cm->cmsg_level = SOL_SOCKET;
	cm->cmsg_type = SCM_RIGHTS;
	cm->cmsg_len = CMSG_LEN(sizeof theirs);
	memcpy(CMSG_DATA(cm), theirs, sizeof theirs);
	pthread_mutex_lock(&z->lock);
	ssize_t n;
	while ((n = sendmsg(z->sock, &msg, MSG_NOSIGNAL)) < 0 && errno == EINTR)
		;
	pthread_mutex_unlock(&z->lock);
	int e = errno;
	for (int i = 0; i < 3; i++)
		close(theirs[i]);
	if (n != (ssize_t)sizeof *job) {
		close(go[1]), close(body[0]), close(events[0]);
		errno = e;
		return false;
	}
	p->go = go[1];
	p->body = body[0];
	p->events = events[0];
	return true;
}

void booth_worker_pipes_close(struct booth_worker_pipes *p)
{
	int *fds[3] = { &p->go, &p->body, &p->events };
	for (int i = 0; i < 3; i++)
		if (*fds[i] >= 0) {
			close(*fds[i]);
			*fds[i] = -1;
		}
}

void booth_zygote_stop(struct booth_zygote *z)
{
	if (z->pid <= 0)
		return;
	close(z->sock);
	kill(z->pid, SIGTERM);
	waitpid(z->pid, NULL, 0);
	z->pid = 0;
	pthread_mutex_destroy(&z->lock);
}
