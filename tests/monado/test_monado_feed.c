/* A fake Monado remote hub: listens on 127.0.0.1 on an ephemeral port, greets
 * like Monado (two 376-byte packets), and checks every packet monado-feed
 * sends byte for byte against the r_remote_data layout of issue 9 and the
 * trace's poses and buttons. The offsets below are written out from that
 * layout on purpose, not taken from the feeder's struct. */
#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <netinet/in.h>
#include <poll.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "loopback.h"
#include "trace.h"

#define PACKET 376
#define HEAD_CENTER 104   /* 8 + 2 views x 48 */
#define PER_VIEW_VALID 132
#define LEFT 136
#define RIGHT 256
/* within a controller */
#define C_LINEAR_VELOCITY 28
#define C_TRIGGER 72
#define C_SQUEEZE 76
#define C_SQUEEZE_FORCE 80
#define C_HAND_TRACKING_ACTIVE 104
#define C_ACTIVE 105
#define C_SYSTEM_CLICK 106
#define C_SYSTEM_TOUCH 107
#define C_A_CLICK 108
#define C_A_TOUCH 109
#define C_B_CLICK 110
#define C_B_TOUCH 111
#define C_TRIGGER_CLICK 112
#define C_TRIGGER_TOUCH 113

#define FRAMES 12
#define IO_TIMEOUT_MS 10000 /* only against a hang; nothing is timed */

static const char *g_feeder;
static char g_dir[64];
static char g_trace_path[128];
static ebt_trace g_trace;

/* ---- the trace ----------------------------------------------------------------- */

static void make_trace(void)
{
	char err[EBT_ERR_SIZE];
	assert_true(ebt_trace_init(&g_trace, 50.0, "synthetic (test_monado_feed)", "CC0-1.0", NULL));
	for (int i = 0; i < FRAMES; i++) {
		ebt_frame f;
		ebt_frame_init(&f);
		f.time = 0.02 * i;
		float a = 0.1f * (float)i, s = sinf(a / 2), c = cosf(a / 2);
		f.head.valid = i != 0 && i != 4; /* the first frame too: then the hub's own head stays */
		f.head.pose = (eb_pose){{0.0f, s, 0.0f, c}, {0.01f * (float)i, 1.62f, -0.003f * (float)i}};
		for (int side = 0; side < EB_SIDE_COUNT; side++) {
			ebt_hand *h = &f.hands[side];
			h->grip.valid = !(side == EB_SIDE_LEFT && (i == 5 || i == 6));
			h->grip.pose = (eb_pose){{s, 0.0f, 0.0f, c},
			                         {(side ? 0.25f : -0.25f) + 0.001f * (float)i, 1.1f, -0.3f}};
			h->aim = h->grip;
			h->buttons.primary = (i + side) % 2 == 0;
			h->buttons.secondary = (i + side) % 3 == 0;
			h->buttons.menu = side == EB_SIDE_LEFT && i % 4 == 1;
			h->buttons.trigger = (float)i / (float)(FRAMES - 1);
			h->buttons.trigger_click = h->buttons.trigger > 0.7f;
			h->buttons.squeeze = side ? 0.5f : 0.0f;
			h->buttons.squeeze_click = side && i > 6;
		}
		assert_true(ebt_trace_append(&g_trace, &f, err, sizeof(err)));
	}
	assert_true(ebt_trace_write_file(g_trace_path, &g_trace, err, sizeof(err)));
}

/* ---- processes and sockets -------------------------------------------------------- */

typedef struct child {
	pid_t pid;
	int in, out, err; /* our ends of its stdin, stdout, stderr */
} child;

static child spawn(const char *const *argv)
{
	int in[2], out[2], err[2];
	assert_int_equal(pipe(in), 0);
	assert_int_equal(pipe(out), 0);
	assert_int_equal(pipe(err), 0);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		dup2(in[0], 0);
		dup2(out[1], 1);
		dup2(err[1], 2);
		for (int fd = 3; fd < 64; fd++)
			close(fd);
		execv(argv[0], (char *const *)argv);
		_exit(127);
	}
	close(in[0]);
	close(out[1]);
	close(err[1]);
	return (child){pid, in[1], out[0], err[0]};
}

/* Everything the child wrote to stderr, then its exit status. */
static int finish(child *c, char *stderr_text, size_t size)
{
	if (c->in >= 0)
		close(c->in);
	size_t have = 0;
	for (;;) {
		struct pollfd p = {.fd = c->err, .events = POLLIN};
		if (poll(&p, 1, IO_TIMEOUT_MS) <= 0)
			break;
		ssize_t n = read(c->err, stderr_text + have, size - 1 - have);
		if (n <= 0)
			break;
		have += (size_t)n;
		if (have == size - 1)
			break;
	}
	stderr_text[have] = '\0';
	int status = 0;
	assert_int_equal(waitpid(c->pid, &status, 0), c->pid);
	close(c->out);
	close(c->err);
	assert_true(WIFEXITED(status));
	return WEXITSTATUS(status);
}

static int listen_loopback(uint16_t *out_port)
{
	int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
	assert_true(fd >= 0);
	struct sockaddr_in a = {.sin_family = AF_INET, .sin_port = 0};
	a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	assert_int_equal(bind(fd, (struct sockaddr *)&a, sizeof(a)), 0);
	assert_int_equal(listen(fd, 1), 0);
	socklen_t len = sizeof(a);
	assert_int_equal(getsockname(fd, (struct sockaddr *)&a, &len), 0);
	*out_port = ntohs(a.sin_port);
	return fd;
}

static int accept_within(int listener)
{
	struct pollfd p = {.fd = listener, .events = POLLIN};
	assert_int_equal(poll(&p, 1, IO_TIMEOUT_MS), 1);
	int fd = accept(listener, NULL, NULL);
	assert_true(fd >= 0);
	return fd;
}

/* False at end of stream; fails the test on a timeout. */
static bool read_exactly(int fd, uint8_t *buf, size_t size)
{
	size_t have = 0;
	while (have < size) {
		struct pollfd p = {.fd = fd, .events = POLLIN};
		assert_int_equal(poll(&p, 1, IO_TIMEOUT_MS), 1);
		ssize_t n = read(fd, buf + have, size - have);
		/* a peer that closes with our bytes unread resets the connection */
		if (n == 0 || (n < 0 && errno == ECONNRESET))
			return false;
		assert_true(n > 0);
		have += (size_t)n;
	}
	return true;
}

static void write_exactly(int fd, const void *buf, size_t size)
{
	assert_int_equal(send(fd, buf, size, MSG_NOSIGNAL), (ssize_t)size);
}

static void put_f32(uint8_t *p, size_t at, float v)
{
	memcpy(p + at, &v, 4);
}

static float get_f32(const uint8_t *p, size_t at)
{
	float v;
	memcpy(&v, p + at, 4);
	return v;
}

/* Monado's greeting: its reset state and its latest state. */
static const float HUB_HEAD[7] = {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 1.6f, 0.0f};

static void greet(int fd, const char header[8])
{
	uint8_t packet[PACKET];
	memset(packet, 0, sizeof(packet));
	memcpy(packet, header, 8);
	for (int k = 0; k < 7; k++)
		put_f32(packet, HEAD_CENTER + 4 * (size_t)k, HUB_HEAD[k]);
	write_exactly(fd, packet, sizeof(packet)); /* reset */
	write_exactly(fd, packet, sizeof(packet)); /* latest */
}

/* The feeder on the trace, sending to `port`, with one more option and its
 * value (either may be NULL: then the list ends there). */
static child spawn_feeder(uint16_t port, const char *option, const char *value)
{
	char port_text[16];
	snprintf(port_text, sizeof(port_text), "%u", (unsigned)port);
	const char *argv[] = {g_feeder, g_trace_path, "--port", port_text, option, value, NULL};
	return spawn(argv);
}

/* The head the hub greeted with: what a packet says until the trace has a valid head. */
static eb_pose hub_head(void)
{
	eb_pose head;
	memcpy(head.orientation, HUB_HEAD, sizeof(head.orientation));
	memcpy(head.position, HUB_HEAD + 4, sizeof(head.position));
	return head;
}

/* ---- what a packet must say ---------------------------------------------------------- */

static void expect_pose(const uint8_t *p, size_t at, const eb_pose *pose)
{
	for (int k = 0; k < 4; k++)
		assert_float_equal(get_f32(p, at + 4 * (size_t)k), pose->orientation[k], 1e-6f);
	for (int k = 0; k < 3; k++)
		assert_float_equal(get_f32(p, at + 16 + 4 * (size_t)k), pose->position[k], 1e-6f);
}

static void expect_controller(const uint8_t *p, size_t base, const ebt_hand *hand, bool left)
{
	const uint8_t *c = p + base;
	assert_int_equal(c[C_ACTIVE], hand->grip.valid ? 1 : 0);
	if (hand->grip.valid)
		expect_pose(p, base, &hand->grip.pose);
	for (size_t k = 0; k < 6; k++) /* velocities: the trace has none */
		assert_float_equal(get_f32(p, base + C_LINEAR_VELOCITY + 4 * k), 0.0f, 0.0f);
	const ebt_buttons *b = &hand->buttons;
	assert_float_equal(get_f32(p, base + C_TRIGGER), b->trigger, 1e-6f);
	assert_float_equal(get_f32(p, base + C_SQUEEZE), b->squeeze, 1e-6f);
	assert_float_equal(get_f32(p, base + C_SQUEEZE_FORCE), b->squeeze_click ? 1.0f : 0.0f, 0.0f);
	assert_int_equal(c[C_HAND_TRACKING_ACTIVE], 0);
	assert_int_equal(c[C_A_CLICK], b->primary);
	assert_int_equal(c[C_A_TOUCH], b->primary);
	assert_int_equal(c[C_B_CLICK], b->secondary);
	assert_int_equal(c[C_B_TOUCH], b->secondary);
	assert_int_equal(c[C_SYSTEM_CLICK], left && b->menu);
	assert_int_equal(c[C_SYSTEM_TOUCH], left && b->menu);
	assert_int_equal(c[C_TRIGGER_CLICK], b->trigger_click);
	assert_int_equal(c[C_TRIGGER_TOUCH], b->trigger > 0.0f || b->trigger_click);
	for (size_t k = 52; k < 72; k++) /* hand curl: none */
		assert_int_equal(c[k], 0);
	for (size_t k = 84; k < 104; k++) /* thumbstick, trackpad: the trace has none */
		assert_int_equal(c[k], 0);
	for (size_t k = C_TRIGGER_TOUCH + 1; k < 120; k++) /* stick and pad bools, then padding */
		assert_int_equal(c[k], 0);
}

static void expect_packet(const uint8_t *p, size_t index, eb_pose *io_head)
{
	const ebt_frame *f = &g_trace.frames[index];
	assert_memory_equal(p, "mndrmt3\0", 8);
	if (f->head.valid)
		*io_head = f->head.pose; /* otherwise the last head sent (or the hub's) stays */
	expect_pose(p, HEAD_CENTER, io_head);
	assert_int_equal(p[PER_VIEW_VALID], 0);
	assert_int_equal(p[PER_VIEW_VALID + 1] | p[PER_VIEW_VALID + 2] | p[PER_VIEW_VALID + 3], 0);
	for (size_t view = 0; view < 2; view++) {
		size_t at = 8 + 48 * view;
		/* fov left < 0 < right, down < 0 < up; unit orientation; eyes either side */
		assert_true(get_f32(p, at) < 0.0f && get_f32(p, at + 4) > 0.0f);
		assert_true(get_f32(p, at + 8) > 0.0f && get_f32(p, at + 12) < 0.0f);
		assert_float_equal(get_f32(p, at + 16 + 12), 1.0f, 0.0f);
		assert_true(view == 0 ? get_f32(p, at + 32) < 0.0f : get_f32(p, at + 32) > 0.0f);
		uint32_t pad;
		memcpy(&pad, p + at + 44, 4);
		assert_int_equal(pad, 0);
	}
	expect_controller(p, LEFT, &f->hands[EB_SIDE_LEFT], true);
	expect_controller(p, RIGHT, &f->hands[EB_SIDE_RIGHT], false);
}

/* The trace's frames, one packet each, in order. */
static void expect_every_packet(int conn)
{
	eb_pose head = hub_head();
	for (size_t i = 0; i < FRAMES; i++) {
		uint8_t packet[PACKET];
		assert_true(read_exactly(conn, packet, sizeof(packet)));
		expect_packet(packet, i, &head);
	}
}

/* ---- tests ----------------------------------------------------------------------------- */

static void test_step_mode_packets(void **unused)
{
	(void)unused;
	uint16_t port;
	int listener = listen_loopback(&port);
	child c = spawn_feeder(port, "--step", NULL);
	int conn = accept_within(listener);
	greet(conn, "mndrmt3\0");

	FILE *answers = fdopen(dup(c.out), "r");
	assert_non_null(answers);
	eb_pose head = hub_head();
	for (size_t i = 0; i < FRAMES; i++) {
		uint8_t packet[PACKET];
		/* nothing arrives before it is asked for */
		struct pollfd p = {.fd = conn, .events = POLLIN};
		assert_int_equal(poll(&p, 1, 0), 0);
		assert_int_equal(write(c.in, "\n", 1), 1);
		assert_true(read_exactly(conn, packet, sizeof(packet)));
		expect_packet(packet, i, &head);
		char line[128];
		assert_non_null(fgets(line, sizeof(line), answers));
		size_t index;
		double time;
		assert_int_equal(sscanf(line, "frame %zu %lf", &index, &time), 2);
		assert_int_equal(index, i);
		assert_float_equal(time, g_trace.frames[i].time, 1e-6);
	}
	fclose(answers);
	char err[1024];
	assert_int_equal(finish(&c, err, sizeof(err)), 0);
	uint8_t extra;
	assert_false(read_exactly(conn, &extra, 1)); /* closed after the last frame */
	close(conn);
	close(listener);
}

static void test_realtime_mode_packets(void **unused)
{
	(void)unused;
	uint16_t port;
	int listener = listen_loopback(&port);
	child c = spawn_feeder(port, NULL, NULL);
	int conn = accept_within(listener);
	greet(conn, "mndrmt3\0");
	expect_every_packet(conn);
	uint8_t extra;
	assert_false(read_exactly(conn, &extra, 1));
	char err[1024];
	assert_int_equal(finish(&c, err, sizeof(err)), 0);
	close(conn);
	close(listener);
}

static void test_refuses_other_addresses(void **unused)
{
	(void)unused;
	const char *refused[] = {"192.0.2.1", "10.0.0.1", "0.0.0.0", "::", "2001:db8::1",
	                         "example.com", "127.0.0.1.example.com", ""};
	for (size_t i = 0; i < sizeof(refused) / sizeof(refused[0]); i++) {
		assert_false(ebt_loopback_address_ok(refused[i]));
		const char *argv[] = {g_feeder, g_trace_path, "--address", refused[i], NULL};
		child c = spawn(argv);
		char err[1024];
		assert_int_equal(finish(&c, err, sizeof(err)), 2);
		assert_non_null(strstr(err, "only loopback"));
	}
	const char *allowed[] = {"127.0.0.1", "127.1.2.3", "::1", "localhost", "::ffff:127.0.0.1"};
	for (size_t i = 0; i < sizeof(allowed) / sizeof(allowed[0]); i++)
		assert_true(ebt_loopback_address_ok(allowed[i]));
}

static void test_refuses_a_hub_of_another_protocol(void **unused)
{
	(void)unused;
	uint16_t port;
	int listener = listen_loopback(&port);
	child c = spawn_feeder(port, NULL, NULL);
	int conn = accept_within(listener);
	greet(conn, "mndrmt2\0");
	char err[1024];
	assert_int_equal(finish(&c, err, sizeof(err)), 1);
	assert_non_null(strstr(err, "mndrmt2"));
	assert_non_null(strstr(err, "mndrmt3"));
	uint8_t byte;
	assert_false(read_exactly(conn, &byte, 1)); /* sent nothing */
	close(conn);
	close(listener);
}

/* A listener that is not Monado: it closes after part of a packet, or before
 * sending anything. The feeder says what happened and sends nothing. */
static void test_hub_that_breaks_off(void **unused)
{
	(void)unused;
	for (int variant = 0; variant < 2; variant++) {
		uint16_t port;
		int listener = listen_loopback(&port);
		child c = spawn_feeder(port, NULL, NULL);
		int conn = accept_within(listener);
		uint8_t half[100];
		memset(half, 0, sizeof(half));
		memcpy(half, "mndrmt3\0", 8);
		if (variant == 0)
			write_exactly(conn, half, sizeof(half)); /* then close */
		else
			shutdown(conn, SHUT_WR); /* nothing, then end of stream */
		if (variant == 0)
			close(conn);
		char err[1024];
		assert_int_equal(finish(&c, err, sizeof(err)), 1);
		if (variant == 0) {
			assert_non_null(strstr(err, "closed the connection after 100 bytes"));
		} else {
			assert_non_null(strstr(err, "reset packet"));
			uint8_t byte;
			assert_false(read_exactly(conn, &byte, 1));
			close(conn);
		}
		close(listener);
	}
}

/* --wait: the feeder started before Monado keeps trying until the hub listens. */
static void test_waits_for_the_hub(void **unused)
{
	(void)unused;
	uint16_t port;
	int listener = listen_loopback(&port);
	close(listener); /* nobody listens on it yet */
	child c = spawn_feeder(port, "--wait", "20");
	struct timespec pause = {0, 300 * 1000 * 1000};
	nanosleep(&pause, NULL); /* let it be refused a few times */
	listener = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
	int one = 1;
	setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
	struct sockaddr_in a = {.sin_family = AF_INET, .sin_port = htons(port)};
	a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	assert_int_equal(bind(listener, (struct sockaddr *)&a, sizeof(a)), 0);
	assert_int_equal(listen(listener, 1), 0);
	int conn = accept_within(listener);
	greet(conn, "mndrmt3\0");
	expect_every_packet(conn);
	char err[1024];
	assert_int_equal(finish(&c, err, sizeof(err)), 0);
	close(conn);
	close(listener);
}

static void test_no_hub(void **unused)
{
	(void)unused;
	uint16_t port;
	int listener = listen_loopback(&port);
	close(listener); /* a port nobody listens on */
	child c = spawn_feeder(port, NULL, NULL);
	char err[1024];
	assert_int_equal(finish(&c, err, sizeof(err)), 1);
	assert_non_null(strstr(err, "cannot connect"));
}

static void test_bad_trace_and_arguments(void **unused)
{
	(void)unused;
	char bad[160];
	snprintf(bad, sizeof(bad), "%s/bad.json", g_dir);
	FILE *f = fopen(bad, "w");
	assert_non_null(f);
	fputs("{\"format\": \"embody-trace\", \"version\": 1, \"frames\": [", f);
	fclose(f);
	const char *argv[] = {g_feeder, bad, NULL};
	child c = spawn(argv);
	char err[1024];
	assert_int_equal(finish(&c, err, sizeof(err)), 1);
	assert_non_null(strstr(err, "bad.json"));

	const char *no_port[] = {g_feeder, g_trace_path, "--port", "70000", NULL};
	c = spawn(no_port);
	assert_int_equal(finish(&c, err, sizeof(err)), 2);
	assert_non_null(strstr(err, "--port"));

	const char *nothing[] = {g_feeder, NULL};
	c = spawn(nothing);
	assert_int_equal(finish(&c, err, sizeof(err)), 2);
	assert_non_null(strstr(err, "no trace"));
}

static int setup(void **unused)
{
	(void)unused;
	snprintf(g_dir, sizeof(g_dir), "/tmp/embody-monado-feed-XXXXXX");
	if (mkdtemp(g_dir) == NULL)
		return -1;
	snprintf(g_trace_path, sizeof(g_trace_path), "%s/trace.json", g_dir);
	make_trace();
	signal(SIGPIPE, SIG_IGN);
	return 0;
}

static int teardown(void **unused)
{
	(void)unused;
	char path[160];
	snprintf(path, sizeof(path), "%s/bad.json", g_dir);
	unlink(path);
	unlink(g_trace_path);
	rmdir(g_dir);
	ebt_trace_fini(&g_trace);
	return 0;
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fprintf(stderr, "usage: %s PATH-TO-monado-feed\n", argv[0]);
		return 2;
	}
	g_feeder = argv[1];
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_step_mode_packets),
		cmocka_unit_test(test_realtime_mode_packets),
		cmocka_unit_test(test_refuses_other_addresses),
		cmocka_unit_test(test_refuses_a_hub_of_another_protocol),
		cmocka_unit_test(test_hub_that_breaks_off),
		cmocka_unit_test(test_waits_for_the_hub),
		cmocka_unit_test(test_no_hub),
		cmocka_unit_test(test_bad_trace_and_arguments),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
