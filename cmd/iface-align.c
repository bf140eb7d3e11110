/* iface-align - audio + transcript in, phoneme stream out: Viterbi forced
 * alignment with parallel decoding over models and VTLN warps (paper §3).
 * See man/iface-align.1. */
#include <stdlib.h>
#include <string.h>

#include "asr/align.h"
#include "asr/alignjob.h"
#include "streams/phone_formats.h"
#include "util/cli.h"
#include "util/die.h"
#include "util/output.h"

static const char usage[] =
"usage: iface-align [-m MODEL]... [--lang ja|en] (-t TEXTFILE | --text TEXT | -p PHONES)\n"
"                   [--warp LIST | --child] [--adapt] [--format FMT] [-o OUT] [AUDIO|-]\n"
"       iface-align --free [-m MODEL]... [--warp LIST | --child] [--adapt] [AUDIO|-]\n"
"\n"
"Align AUDIO (any format libsndfile reads; default stdin) to its transcript\n"
"and write one line per phone: start end phone score (iface-phonemes 1).\n"
"With --free, recognise the phones without a transcript instead.\n"
"\n"
"  -t, --text-file FILE  the transcript: Japanese text (kanji, kana, ...), or\n"
"                        English words with --lang en\n"
"      --text TEXT       the transcript given on the command line\n"
"  -p, --phones PHONES   phones of the language's set; '|' or ',' = optional pause\n"
"  -l, --lang LANG       ja (default: Japanese, Julius phones) or en (English\n"
"                        through CMUdict, ARPAbet phones, the Sphinx model)\n"
"      --dict FILE       CMU pronouncing dictionary for --lang en\n"
"  -m, --model MODEL     acoustic model (Julius .binhmm, its compiled .ifhmm,\n"
"                        HTK MMF, or a CMU Sphinx model directory), or tri or\n"
"                        mono: the installed Julius triphone or monophone\n"
"                        model; repeat it to decode with several: the best\n"
"                        log-likelihood wins (default: tri; for --lang en, or\n"
"                        when it is missing, pocketsphinx-en-us's model)\n"
"      --hmmlist FILE    logical-to-physical HMM list for the models (default:\n"
"                        logicalTri beside a triphone model; with it the\n"
"                        model is parsed, not loaded from its image)\n"
"      --warp LIST       VTLN warp factors to try with every model, e.g.\n"
"                        1.0,0.94,0.88,0.82 (< 1: shorter vocal tract, child),\n"
"                        compared with the warp's log-Jacobian added\n"
"      --child           the same as --warp 1.0,0.94,0.88,0.82\n"
"      --adapt           adapt the model to the utterance (MLLR of its means\n"
"                        from a first pass, then a second pass): more\n"
"                        accurate in noise, twice the CPU; Julius models\n"
"                        only; the default with --free\n"
"      --no-adapt        one pass with the model as it is (the default\n"
"                        without --free)\n"
"      --adapt-iterations N\n"
"                        rounds of adaptation and decoding (default 1, at\n"
"                        most 5)\n"
"      --noise-adapt     fit the silence and pause models to the take's own\n"
"                        noise (its first pass's silences and first and last\n"
"                        100 ms), then decode again (the default without\n"
"                        --free; Julius models only)\n"
"      --no-noise-adapt  the silence models as trained\n"
"      --noise-weight W  share of the take's noise in the silence models\n"
"                        (default 0.5)\n"
"      --noise-components K\n"
"                        Gaussians of the take's noise (default 4)\n"
"      --noise-rounds N  rounds of noise fitting and decoding (default 2,\n"
"                        at most 5)\n"
"      --noise-energy G  weight of the frame energy's log-likelihood in the\n"
"                        adapted models (default 1; 0: none)\n"
"      --noise-split S   the quiet frames count as noise when the take's two\n"
"                        energy classes are S standard deviations apart\n"
"                        (default 1)\n"
"      --noise-pauses    adapt the short pause (sp) too, not only the begin\n"
"                        and end silences\n"
"      --no-speech-span  no speech-span prior (by default, in forced\n"
"                        alignment, phones pay W a frame outside the span\n"
"                        where the take's level envelope puts the line and\n"
"                        its margins, silE pays W on the line's loud frames)\n"
"      --speech-span-weight W\n"
"                        the prior's cost per frame (default 30; 0: none)\n"
"      --speech-span-level A\n"
"                        loud frames: A of the way from the noise level to\n"
"                        the line's peak (default 0.5)\n"
"      --speech-span-margins LEAD,TAIL\n"
"                        seconds before and after the loud frames where\n"
"                        phones cost nothing (default 0.25,0.8)\n"
"      --speech-span-end E\n"
"                        silE's cost on the line's loud frames, times W\n"
"                        (default 1; 0: none)\n"
"      --duration-prior R\n"
"                        a phone state's stay costs 2 (log) per frame past R\n"
"                        times the utterance's mean frames per state (at\n"
"                        least 6); 0: none (default 4; forced alignment only)\n"
"      --beam B          initial Viterbi beam, natural log (default 600;\n"
"                        with --free: the pruning beam, default 150, 80 with a\n"
"                        triphone model and exact contexts)\n"
"      --free            no transcript: phoneme recognition under a grammar of\n"
"                        Japanese syllables weighted by a mora bigram\n"
"      --bigram FILE     the mora bigram of --free, or its compiled image\n"
"                        (default: the installed acoustic-models/mora-bigram.txt\n"
"                        through its .ifgram image beside it when there is one;\n"
"                        'none': grammar only)\n"
"      --lm-weight W     scale of the bigram's log probabilities (default 4,\n"
"                        6 with a triphone model)\n"
"      --penalty P       log score added at each recognised mora (default 0)\n"
"      --vowel-penalty P log score added at each mora that is a vowel alone,\n"
"                        on top of --penalty (default -24)\n"
"      --stay-cap N      a phone state's stay costs 2 (log) per frame past N\n"
"                        frames (default 6; 0: none; free mode's duration cap)\n"
"      --pseudo-contexts with a triphone model, score a mora's right context\n"
"                        by pseudo-phones instead of a copy of the mora per\n"
"                        context (--exact-contexts, the default)\n"
"  -f, --format FMT      phonemes (default), lab, textgrid, json or htk\n"
"  -o, --output OUT      write to OUT (atomically) instead of stdout\n"
"      --info            print the models' sizes and exit\n"
"      --timing          print where the CPU time went on stderr\n"
"  -q, --quiet           do not name badly scoring phones on stderr\n"
"  -h, --help            show this help\n"
"      --version         show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_TEXT = CLI_OPT_LONG, OPT_DICT, OPT_HMMLIST, OPT_WARP, OPT_CHILD, OPT_BEAM, OPT_DURATION_PRIOR,
	       OPT_FREE, OPT_BIGRAM, OPT_LM_WEIGHT, OPT_PENALTY, OPT_VOWEL_PENALTY, OPT_STAY_CAP, OPT_EXACT_CONTEXTS, OPT_PSEUDO_CONTEXTS,
	       OPT_ADAPT, OPT_NO_ADAPT, OPT_ADAPT_ITERATIONS, OPT_INFO, OPT_TIMING,
	       OPT_NOISE_ADAPT, OPT_NO_NOISE_ADAPT, OPT_NOISE_WEIGHT, OPT_NOISE_COMPONENTS, OPT_NOISE_ROUNDS,
	       OPT_NOISE_ENERGY, OPT_NOISE_SPLIT, OPT_NOISE_PAUSES, OPT_NO_SPEECH_SPAN, OPT_SPEECH_SPAN_WEIGHT,
	       OPT_SPEECH_SPAN_LEVEL, OPT_SPEECH_SPAN_MARGINS, OPT_SPEECH_SPAN_END };
	static const struct option options[] = {
		{ "text-file", required_argument, 0, 't' },
		{ "text", required_argument, 0, OPT_TEXT },
		{ "phones", required_argument, 0, 'p' },
		{ "model", required_argument, 0, 'm' },
		{ "lang", required_argument, 0, 'l' },
		{ "dict", required_argument, 0, OPT_DICT },
		{ "hmmlist", required_argument, 0, OPT_HMMLIST },
		{ "warp", required_argument, 0, OPT_WARP },
		{ "child", no_argument, 0, OPT_CHILD },
		{ "beam", required_argument, 0, OPT_BEAM },
		{ "duration-prior", required_argument, 0, OPT_DURATION_PRIOR },
		{ "free", no_argument, 0, OPT_FREE },
		{ "bigram", required_argument, 0, OPT_BIGRAM },
		{ "lm-weight", required_argument, 0, OPT_LM_WEIGHT },
		{ "penalty", required_argument, 0, OPT_PENALTY },
		{ "vowel-penalty", required_argument, 0, OPT_VOWEL_PENALTY },
		{ "stay-cap", required_argument, 0, OPT_STAY_CAP },
		{ "exact-contexts", no_argument, 0, OPT_EXACT_CONTEXTS },
		{ "pseudo-contexts", no_argument, 0, OPT_PSEUDO_CONTEXTS },
		{ "adapt", no_argument, 0, OPT_ADAPT },
		{ "no-adapt", no_argument, 0, OPT_NO_ADAPT },
		{ "adapt-iterations", required_argument, 0, OPT_ADAPT_ITERATIONS },
		{ "noise-adapt", no_argument, 0, OPT_NOISE_ADAPT },
		{ "no-noise-adapt", no_argument, 0, OPT_NO_NOISE_ADAPT },
		{ "noise-weight", required_argument, 0, OPT_NOISE_WEIGHT },
		{ "noise-components", required_argument, 0, OPT_NOISE_COMPONENTS },
		{ "noise-rounds", required_argument, 0, OPT_NOISE_ROUNDS },
		{ "noise-energy", required_argument, 0, OPT_NOISE_ENERGY },
		{ "noise-split", required_argument, 0, OPT_NOISE_SPLIT },
		{ "noise-pauses", no_argument, 0, OPT_NOISE_PAUSES },
		{ "no-speech-span", no_argument, 0, OPT_NO_SPEECH_SPAN },
		{ "speech-span-weight", required_argument, 0, OPT_SPEECH_SPAN_WEIGHT },
		{ "speech-span-level", required_argument, 0, OPT_SPEECH_SPAN_LEVEL },
		{ "speech-span-margins", required_argument, 0, OPT_SPEECH_SPAN_MARGINS },
		{ "speech-span-end", required_argument, 0, OPT_SPEECH_SPAN_END },
		{ "format", required_argument, 0, 'f' },
		{ "output", required_argument, 0, 'o' },
		{ "info", no_argument, 0, OPT_INFO },
		{ "timing", no_argument, 0, OPT_TIMING },
		{ "quiet", no_argument, 0, 'q' },
		CLI_OPTIONS_END,
	};
	struct align_request req;
	align_request_init(&req);
	const char *out_path = "-";
	enum phone_out_format fmt = PHONE_OUT_NATIVE;
	bool info = false;
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "t:p:m:l:f:o:qh", options, NULL)) != -1;) {
		switch (c) {
		case 't': align_request_transcript(&req, TRANSCRIPT_FILE, optarg); break;
		case OPT_TEXT: align_request_transcript(&req, TRANSCRIPT_TEXT, optarg); break;
		case 'p': align_request_transcript(&req, TRANSCRIPT_PHONES, optarg); break;
		case 'm': align_request_model(&req, optarg); break;
		case 'l': align_request_lang(&req, "--lang", optarg); break;
		case OPT_DICT: req.dict = optarg; break;
		case OPT_HMMLIST: req.hmmlist = optarg; break;
		case OPT_WARP: align_request_warps(&req, "--warp", optarg); break;
		case OPT_CHILD: align_request_warps(&req, "--child", ALIGN_CHILD_WARPS); break;
		case OPT_BEAM: req.beam = cli_number("--beam", optarg, 1, 1e9); break;
		case OPT_DURATION_PRIOR: req.duration = cli_number("--duration-prior", optarg, 0, 1000);
			if (req.duration == 0) req.duration = -1;   /* none */
			break;
		case OPT_FREE: align_request_free_mode(&req); break;
		case OPT_BIGRAM: req.bigram = optarg; break;
		case OPT_LM_WEIGHT: req.free_opt.lm_weight = cli_number("--lm-weight", optarg, 0, 100); break;
		case OPT_PENALTY: req.free_opt.penalty = cli_number("--penalty", optarg, -1000, 1000); break;
		case OPT_VOWEL_PENALTY: req.free_opt.vowel_penalty = cli_number("--vowel-penalty", optarg, -1000, 1000); break;
		case OPT_STAY_CAP: req.free_opt.stay_cap = (int)cli_integer("--stay-cap", optarg, 0, 1000); break;
		case OPT_EXACT_CONTEXTS: req.free_opt.pseudo_contexts = false; break;
		case OPT_PSEUDO_CONTEXTS: req.free_opt.pseudo_contexts = true; break;
		case OPT_ADAPT: req.adapt = 1; break;
		case OPT_NO_ADAPT: req.adapt = 0; break;
		case OPT_ADAPT_ITERATIONS: req.adapt_opt.iterations = (int)cli_integer("--adapt-iterations", optarg, 1, ALIGN_MAX_ADAPT_ITERATIONS); break;
		case OPT_NOISE_ADAPT: req.noise_adapt = 1; break;
		case OPT_NO_NOISE_ADAPT: req.noise_adapt = 0; break;
		case OPT_NOISE_WEIGHT: req.noise_opt.weight = cli_number("--noise-weight", optarg, 0.01, 1); break;
		case OPT_NOISE_COMPONENTS: req.noise_opt.components = (int)cli_integer("--noise-components", optarg, 1, NOISE_ADAPT_MAX_COMPONENTS); break;
		case OPT_NOISE_ROUNDS: req.noise_opt.rounds = (int)cli_integer("--noise-rounds", optarg, 1, 5); break;
		case OPT_NOISE_ENERGY: req.noise_opt.energy_weight = cli_number("--noise-energy", optarg, 0, 10); break;
		case OPT_NOISE_SPLIT: req.noise_opt.energy_split = cli_number("--noise-split", optarg, 0, 1e9); break;
		case OPT_NOISE_PAUSES: req.noise_opt.pauses = true; break;
		case OPT_NO_SPEECH_SPAN: req.span_opt.weight = 0; break;
		case OPT_SPEECH_SPAN_WEIGHT: req.span_opt.weight = cli_number("--speech-span-weight", optarg, 0, 100); break;
		case OPT_SPEECH_SPAN_END: req.span_opt.end_weight = cli_number("--speech-span-end", optarg, 0, 100); break;
		case OPT_SPEECH_SPAN_LEVEL: req.span_opt.level = cli_number("--speech-span-level", optarg, 0, 1); break;
		case OPT_SPEECH_SPAN_MARGINS: {
			double m[2];
			if (cli_number_list("--speech-span-margins", optarg, 0, 60, m, 2) != 2)
				die_usage("--speech-span-margins: give LEAD,TAIL (seconds), e.g. 0.3,0.6");
			req.span_opt.lead_margin = m[0];
			req.span_opt.tail_margin = m[1];
			break;
		}
		case 'f':
			if (!phone_format_parse(optarg, &fmt))
				die_usage("unknown --format '%s' (phonemes, lab, textgrid, json, htk)", optarg);
			break;
		case 'o': out_path = optarg; break;
		case OPT_INFO: info = true; break;
		case OPT_TIMING: req.timing = true; break;
		case 'q': req.quiet = true; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	if (info) {
		align_request_load_models(&req);
		struct output out;
		output_open(&out, out_path);
		align_request_info(&req, out.mem);
		output_commit(&out);
		align_request_free(&req);
		return 0;
	}
	req.audio_path = cli_one_input(argc, argv);

	struct phone_seq phones;
	align_request_run(&req, &phones);
	struct output out;
	output_open(&out, out_path);
	phone_format_write(out.mem, &phones, fmt);
	output_commit(&out);
	phonemes_free(&phones);
	align_request_free(&req);
	return 0;
}
