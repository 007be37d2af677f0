/* The reference design's BoneIK-avatar estimator, after Jiang et al. (VRCAI '16):
 * windowed averages of the head forward and of the hand-line perpendicular,
 * stability of each, the aCross and aLinear checks, three cases, and a 0.9/0.1
 * blend toward the chosen forward.
 *
 * Changes from the reference. The first three make the same motion give the
 * same yaw at any frame rate:
 * - The 50-frame window is EB_FORWARD_WINDOW_SECONDS of time (50 frames at
 *   90 Hz); samples are weighted by the time they stand for.
 * - The 0.9/0.1 blend is the first-order lag it is at 90 Hz:
 *   alpha = 1 - 0.9^(90 dt) = 1 - exp(-dt / tau), tau = 0.1055 s.
 * - Every yes/no of the reference (stable, agrees, aCross near 90, aLinear near
 *   0) is a smoothstep between two thresholds, and a case's weight scales the
 *   lag's rate. A hard switch would flip one frame later at 72 Hz than at
 *   120 Hz and, at the lag's full speed, the yaws would part by several degrees.
 *   The weights multiply as the reference's cases nest: head unstable = rate 0
 *   (keep); head stable and hands unstable = rate 1 toward the case-2 target;
 *   both stable = rate "all checks pass" toward the head forward, 0 = keep.
 * The others come from synthetic tests and motion capture (docs/body-forward.md):
 * - The hand line gives an axis, not a direction; its perpendicular is taken
 *   on the head's side. The headset cannot yaw more than ~90 degrees from the
 *   chest, so this is the body's front, also with the arms crossed.
 * - With no usable hands (lost, or closer than EB_FORWARD_MIN_HAND_SPAN) the
 *   hands count as unstable with no opinion: the body follows a stable head.
 * - Where the reference takes "the head forward" because head and hands agree
 *   (case 2 agreeing, case 3), we take the middle of the two: on CMU and
 *   boxing motion capture the head sits ~10 degrees off the chest for long
 *   stretches and the hand line as often the other way.
 * - A fourth case, turning: while the head is unstable, if the hand line
 *   turns the same way by a similar angle, the body is turning (a glance
 *   moves the head alone, a reach turns the hand line against the head), and
 *   the yaw follows the middle of the newest head and hand forwards instead of
 *   waiting for the head to settle. On CMU 01_01 (two 180-degree jump turns)
 *   this takes the 99th-percentile error from 171 to 24 degrees.
 *
 * Thresholds (degrees; full weight below the first, none above the second):
 * - head stable 5..15: the window mean lags a steady head turn by about half
 *   the window (0.28 s), so a turn slower than ~20 deg/s still counts as stable
 *   and is followed, while a glance (100+ deg/s) is unstable within ~0.05 s,
 *   before the body has moved more than a degree.
 * - hands stable 10..20: hands are noisier than the head and a hand line of
 *   0.4 m turns by ~3 degrees per centimetre of lateral jitter.
 * - agree 25..45: the head may look up to ~25 degrees off the chest forward
 *   in ordinary use; a 60 degree look is a head turn, not a body turn.
 * - aCross 20..30 off 90, aLinear 20..30 off 0: "near" in the reference; wide
 *   enough for the hand-line noise above.
 * - turning: head and hand line each 5..15 off their means (a glance or a
 *   turn, not tremor), the smaller at least 0.3..0.6 of the larger (a body
 *   turns both alike; a glance during an arm swing seldom matches so). */
#include <math.h>

#include <cglm/cglm.h>

#include "forward_internal.h"

#define EB_HISTORY_TIME_CONSTANT 0.105458f /* -1 / (90 ln 0.9) seconds */

#define DEG(d) ((d) * (GLM_PIf / 180.0f))
#define EB_HISTORY_HEAD_STABLE_LO DEG(5.0f)
#define EB_HISTORY_HEAD_STABLE_HI DEG(15.0f)
#define EB_HISTORY_HANDS_STABLE_LO DEG(10.0f)
#define EB_HISTORY_HANDS_STABLE_HI DEG(20.0f)
#define EB_HISTORY_AGREE_LO DEG(25.0f)
#define EB_HISTORY_AGREE_HI DEG(45.0f)
#define EB_HISTORY_CROSS_LO DEG(20.0f)
#define EB_HISTORY_CROSS_HI DEG(30.0f)
#define EB_HISTORY_LINEAR_LO DEG(20.0f)
#define EB_HISTORY_LINEAR_HI DEG(30.0f)
/* The hand perpendicular's side is unknown when the head looks along the hand
 * line: between cos 80 and cos 60 its share in the case-2 blend fades in. */
#define EB_HISTORY_SIDE_KNOWN_LO 0.17f
#define EB_HISTORY_SIDE_KNOWN_HI 0.5f
/* A body turn: head and hand line both this far from their window means
 * (the head's then unstable), the same way, the smaller at least this share
 * of the larger. */
#define EB_HISTORY_TURN_LO DEG(5.0f)
#define EB_HISTORY_TURN_HI DEG(15.0f)
#define EB_HISTORY_TURN_RATIO_LO 0.3f
#define EB_HISTORY_TURN_RATIO_HI 0.6f
/* Running sums are recomputed from the samples this often. */
#define EB_HISTORY_RESUM_PUSHES 256
/* A window less covered by usable samples than this is not a history yet. */
#define EB_HISTORY_COVERAGE_LO 0.5f
#define EB_HISTORY_COVERAGE_HI 0.8f

void eb_forward_history_reset(eb_forward_history_state *state, float yaw, bool has_yaw)
{
	state->newest = EB_FORWARD_HISTORY_CAPACITY - 1;
	state->count = 0;
	state->oldest = 0;
	state->span = 0.0f;
	glm_vec3_zero(state->head_sum);
	glm_vec3_zero(state->hands_sum);
	state->head_covered = state->hands_covered = 0.0f;
	state->pushes_since_sum = 0;
	state->last_rate = 0.0f;
	state->yaw = yaw;
	state->has_yaw = has_yaw;
}

/* Each sample stands for the interval since the previous one, valued at the
 * interval's middle (trapezoid rule): weighting the newest value alone would
 * lead the mean by dt/2, which differs between frame rates. The interval's
 * integral is stored with the sample so the window sum is one pass of adds. */
static void integrate(const vec3 value, bool ok, const vec3 older, bool older_ok, float dt,
                      vec3 out_area)
{
	glm_vec3_zero(out_area);
	if (!ok)
		return;
	if (older_ok) {
		glm_vec3_add((float *)value, (float *)older, out_area);
		glm_vec3_scale(out_area, 0.5f * dt, out_area);
	} else {
		glm_vec3_scale((float *)value, dt, out_area);
	}
}

static void add_sample(eb_forward_history_state *state, const eb_forward_sample *s, float sign)
{
	glm_vec3_muladds((float *)s->head_area, sign, state->head_sum);
	glm_vec3_muladds((float *)s->hands_area, sign, state->hands_sum);
	state->head_covered += s->head_ok ? sign * s->dt : 0.0f;
	state->hands_covered += s->hands_ok ? sign * s->dt : 0.0f;
}

static void drop_oldest(eb_forward_history_state *state)
{
	const eb_forward_sample *s = &state->samples[state->oldest];
	add_sample(state, s, -1.0f);
	state->span -= s->dt;
	state->oldest = (state->oldest + 1) % EB_FORWARD_HISTORY_CAPACITY;
}

/* The running sums again from the samples, so that rounding cannot pile up. */
static void resum(eb_forward_history_state *state)
{
	glm_vec3_zero(state->head_sum);
	glm_vec3_zero(state->hands_sum);
	state->head_covered = state->hands_covered = state->span = 0.0f;
	for (int i = state->oldest;; i = (i + 1) % EB_FORWARD_HISTORY_CAPACITY) {
		add_sample(state, &state->samples[i], 1.0f);
		state->span += state->samples[i].dt;
		if (i == state->newest)
			break;
	}
	state->pushes_since_sum = 0;
}

static void push(eb_forward_history_state *state, const eb_forward_frame *frame, float dt)
{
	const eb_forward_sample *older = state->count > 0 ? &state->samples[state->newest] : NULL;
	eb_forward_sample s;
	s.dt = dt;
	s.head_ok = frame->head_ok;
	s.hands_ok = frame->hands_ok;
	glm_vec3_copy((float *)frame->head_dir, s.head_dir);
	glm_vec3_copy((float *)frame->hands_dir, s.hands_dir);
	if (frame->hands_ok) {
		vec3 side;
		if (frame->head_ok)
			glm_vec3_copy(s.head_dir, side);
		else
			eb_forward_dir_of(state->yaw, side);
		if (glm_vec3_dot(s.hands_dir, side) < 0.0f)
			glm_vec3_negate(s.hands_dir);
	}
	integrate(s.head_dir, s.head_ok, older ? older->head_dir : s.head_dir,
	          older && older->head_ok, dt, s.head_area);
	integrate(s.hands_dir, s.hands_ok, older ? older->hands_dir : s.hands_dir,
	          older && older->hands_ok, dt, s.hands_area);

	int slot = (state->newest + 1) % EB_FORWARD_HISTORY_CAPACITY;
	if (state->count == EB_FORWARD_HISTORY_CAPACITY && slot == state->oldest)
		drop_oldest(state); /* a window longer than the buffer: the buffer is the window */
	state->newest = slot;
	if (state->count < EB_FORWARD_HISTORY_CAPACITY)
		state->count++;
	state->samples[slot] = s;
	add_sample(state, &s, 1.0f);
	state->span += dt;
	/* Drop samples while the rest still covers the window. */
	while (state->oldest != state->newest &&
	       state->span - state->samples[state->oldest].dt >= EB_FORWARD_WINDOW_SECONDS)
		drop_oldest(state);
	if (++state->pushes_since_sum >= EB_HISTORY_RESUM_PUSHES)
		resum(state);
}

typedef struct window_means {
	vec3 head, hands;           /* unit mean directions (zero if none) */
	float head_cover, hands_cover; /* fraction of the window with usable samples */
} window_means;

static float finish_mean(const vec3 sum, float covered, float window, vec3 out_mean)
{
	float length = glm_vec3_norm((float *)sum);
	if (!(length > 1e-6f)) {
		glm_vec3_zero(out_mean);
		return 0.0f; /* none, or directions that cancel out */
	}
	glm_vec3_scale((float *)sum, 1.0f / length, out_mean);
	return covered / window;
}

/* Time-weighted means of both directions over the window; the oldest sample
 * counts with the part of its interval that is inside. */
static void window_means_of(const eb_forward_history_state *state, window_means *out)
{
	const eb_forward_sample *oldest = &state->samples[state->oldest];
	float outside = glm_max(state->span - EB_FORWARD_WINDOW_SECONDS, 0.0f);
	float cut = outside / oldest->dt; /* share of the oldest interval outside */
	vec3 head_sum, hands_sum;
	glm_vec3_copy((float *)state->head_sum, head_sum);
	glm_vec3_copy((float *)state->hands_sum, hands_sum);
	glm_vec3_muladds((float *)oldest->head_area, -cut, head_sum);
	glm_vec3_muladds((float *)oldest->hands_area, -cut, hands_sum);
	float head_covered = state->head_covered - (oldest->head_ok ? outside : 0.0f);
	float hands_covered = state->hands_covered - (oldest->hands_ok ? outside : 0.0f);
	/* Above EB_FORWARD_HISTORY_CAPACITY / window Hz the full buffer is the window. */
	float window = EB_FORWARD_WINDOW_SECONDS;
	if (state->count == EB_FORWARD_HISTORY_CAPACITY && state->span < window)
		window = state->span;
	out->head_cover = finish_mean(head_sum, head_covered, window, out->head);
	out->hands_cover = finish_mean(hands_sum, hands_covered, window, out->hands);
}

/* The cosine glm_vec3_angle takes the arc cosine of, and that angle. */
static float angle_cosine(const vec3 a, const vec3 b)
{
	float norm = 1.0f / (glm_vec3_norm((float *)a) * glm_vec3_norm((float *)b));
	return glm_vec3_dot((float *)a, (float *)b) * norm;
}

static float angle_of(float cosine)
{
	if (cosine > 1.0f)
		return 0.0f;
	if (cosine < -1.0f)
		return GLM_PIf;
	return acosf(cosine);
}

/* A cosine this far beyond an edge's puts the angle beyond the edge by far
 * more than acosf's rounding: the smoothstep is then exactly 0 or 1. */
#define EB_HISTORY_EDGE_MARGIN 1e-5f
/* Inlined into callers with constant edges, whose cosines then fold. */
#define EB_EDGES_FOLD static inline __attribute__((always_inline))

/* glm_smoothstep(lo, hi, angle), the arc cosine taken only between the edges. */
EB_EDGES_FOLD float angle_step(float lo, float hi, float cosine)
{
	if (cosine > cosf(lo) + EB_HISTORY_EDGE_MARGIN)
		return 0.0f;
	if (cosine < cosf(hi) - EB_HISTORY_EDGE_MARGIN)
		return 1.0f;
	return glm_smoothstep(lo, hi, angle_of(cosine));
}

EB_EDGES_FOLD float stability(const vec3 newest, const vec3 mean, float coverage, float lo, float hi)
{
	if (coverage <= 0.0f)
		return 0.0f;
	return glm_smoothstep(EB_HISTORY_COVERAGE_LO, EB_HISTORY_COVERAGE_HI, coverage) *
	       (1.0f - angle_step(lo, hi, angle_cosine(newest, mean)));
}

/* Angle between a direction and a line (no sense), in [0, pi/2], from the
 * cosine of the angle to the line's direction. */
static float line_angle_of(float cosine)
{
	float a = angle_of(cosine);
	return glm_min(a, GLM_PIf - a);
}

/* glm_smoothstep(lo, hi, the angle to a line) and (lo, hi, pi/2 - it), the
 * arc cosine taken only between the edges. */
EB_EDGES_FOLD float line_angle_step(float lo, float hi, float cosine)
{
	if (fabsf(cosine) > cosf(lo) + EB_HISTORY_EDGE_MARGIN)
		return 0.0f;
	if (fabsf(cosine) < cosf(hi) - EB_HISTORY_EDGE_MARGIN)
		return 1.0f;
	return glm_smoothstep(lo, hi, line_angle_of(cosine));
}

EB_EDGES_FOLD float off_line_step(float lo, float hi, float cosine)
{
	if (fabsf(cosine) < sinf(lo) - EB_HISTORY_EDGE_MARGIN)
		return 0.0f;
	if (fabsf(cosine) > sinf(hi) + EB_HISTORY_EDGE_MARGIN)
		return 1.0f;
	return glm_smoothstep(lo, hi, GLM_PI_2f - line_angle_of(cosine));
}

float eb_forward_history_step(eb_forward_history_state *state, const eb_forward_frame *frame, float dt)
{
	if (dt > 0.0f)
		push(state, frame, dt);
	if (!frame->head_ok) {
		state->last_rate = 0.0f;
		return state->yaw; /* case 1: no head, keep */
	}
	if (!state->has_yaw) {
		state->yaw = eb_forward_yaw_of(frame->head_dir);
		state->has_yaw = true;
		return state->yaw;
	}
	if (!(dt > 0.0f))
		return state->yaw;

	window_means means;
	window_means_of(state, &means);
	float *mean_head = means.head;
	float coverage = means.head_cover;
	const eb_forward_sample *newest = &state->samples[state->newest];
	float head_stable = stability(newest->head_dir, mean_head, coverage,
	                              EB_HISTORY_HEAD_STABLE_LO, EB_HISTORY_HEAD_STABLE_HI);
	float head_yaw = eb_forward_yaw_of(mean_head);

	/* Case 2 (hands unstable): rate_blend toward blend_target.
	 * Case 3 (both stable): rate_head toward the head forward.
	 * Turning (head unstable, hands turning with it): rate_turn toward turn_target. */
	float rate_blend = head_stable;
	float blend_target = head_yaw;
	float rate_head = 0.0f;
	float rate_turn = 0.0f;
	float turn_target = 0.0f;
	float agreed_yaw = head_yaw;

	float *mean_hands = means.hands;
	float hands_coverage = frame->hands_ok ? means.hands_cover : 0.0f;
	if (hands_coverage > 0.0f) {
		float hands_stable = stability(newest->hands_dir, mean_hands, hands_coverage,
		                               EB_HISTORY_HANDS_STABLE_LO, EB_HISTORY_HANDS_STABLE_HI);
		float agree = 1.0f - angle_step(EB_HISTORY_AGREE_LO, EB_HISTORY_AGREE_HI,
		                                angle_cosine(mean_head, mean_hands));

		float side_known = glm_smoothstep(EB_HISTORY_SIDE_KNOWN_LO, EB_HISTORY_SIDE_KNOWN_HI,
		                                  glm_vec3_dot(mean_head, mean_hands));
		float hands_yaw = eb_forward_yaw_of(mean_hands);
		float blended = head_yaw + 0.5f * side_known * eb_forward_wrap(hands_yaw - head_yaw);
		agreed_yaw = head_yaw + 0.5f * eb_forward_wrap(hands_yaw - head_yaw);
		blend_target = blended + agree * eb_forward_wrap(agreed_yaw - blended);

		float cross_ok = 1.0f - off_line_step(EB_HISTORY_CROSS_LO, EB_HISTORY_CROSS_HI,
		                                      angle_cosine(frame->head_dir, frame->hand_line));
		vec3 to_left;
		glm_vec3_sub((float *)frame->hand[EB_SIDE_LEFT], (float *)frame->head_position, to_left);
		to_left[1] = 0.0f;
		float linear_ok = 0.0f;
		if (glm_vec3_norm(to_left) > 0.01f)
			linear_ok = 1.0f - line_angle_step(EB_HISTORY_LINEAR_LO, EB_HISTORY_LINEAR_HI,
			                                   angle_cosine(to_left, frame->hand_line));
		float checks = glm_max(cross_ok, linear_ok) * agree;

		rate_blend = head_stable * (1.0f - hands_stable);
		rate_head = head_stable * hands_stable * checks;

		/* A glance turns the head alone; reaching turns the hand line against
		 * the head (the right hand forward turns it left); a body turn turns
		 * both the same way by about as much. */
		float newest_head_yaw = eb_forward_yaw_of(newest->head_dir);
		float newest_hands_yaw = eb_forward_yaw_of(newest->hands_dir);
		float head_turn = eb_forward_wrap(newest_head_yaw - head_yaw);
		float hands_turn = eb_forward_wrap(newest_hands_yaw - hands_yaw);
		float ratio = head_turn * hands_turn > 0.0f
		                  ? glm_min(fabsf(head_turn), fabsf(hands_turn)) /
		                        glm_max(fabsf(head_turn), fabsf(hands_turn))
		                  : 0.0f;
		float together = glm_smoothstep(EB_HISTORY_TURN_LO, EB_HISTORY_TURN_HI, fabsf(head_turn)) *
		                 glm_smoothstep(EB_HISTORY_TURN_LO, EB_HISTORY_TURN_HI, fabsf(hands_turn)) *
		                 glm_smoothstep(EB_HISTORY_TURN_RATIO_LO, EB_HISTORY_TURN_RATIO_HI, ratio);
		/* ... measured against a history of both, not against the first samples */
		float history = glm_smoothstep(EB_HISTORY_COVERAGE_LO, EB_HISTORY_COVERAGE_HI,
		                               glm_min(coverage, hands_coverage));
		rate_turn = (1.0f - head_stable) * together * history;
		turn_target = newest_hands_yaw + 0.5f * eb_forward_wrap(newest_head_yaw - newest_hands_yaw);
	}

	float rate = rate_blend + rate_head + rate_turn;
	/* The rates are the lag's speed at this instant; over the step it went
	 * from the last one to this one (trapezoid again, for the same reason). */
	float step_rate = 0.5f * (rate + state->last_rate);
	state->last_rate = rate;
	if (!(rate > 1e-4f))
		return state->yaw;
	float delta = (rate_blend * eb_forward_wrap(blend_target - state->yaw) +
	               rate_head * eb_forward_wrap(agreed_yaw - state->yaw) +
	               rate_turn * eb_forward_wrap(turn_target - state->yaw)) / rate;
	float alpha = 1.0f - expf(-step_rate * dt / EB_HISTORY_TIME_CONSTANT);
	state->yaw = eb_forward_wrap(state->yaw + alpha * delta);
	return state->yaw;
}
