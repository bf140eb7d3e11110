// recorder-worklet.js - the booth's microphone tap (an AudioWorklet): the
// samples of the first channel, posted to the page in blocks of 1024.
'use strict';

class TakeRecorder extends AudioWorkletProcessor {
	constructor() {
		super();
		this.block = new Float32Array(1024);
		this.fill = 0;
		this.port.onmessage = (e) => {   // "flush": what is left, at the stop
			if (e.data === 'flush') {
				this.port.postMessage(this.block.slice(0, this.fill));
				this.fill = 0;
			}
		};
	}

	process(inputs) {
		const ch = inputs[0] && inputs[0][0];
		if (ch) {
			for (let i = 0; i < ch.length; i++) {
				this.block[this.fill++] = ch[i];
				if (this.fill === this.block.length) {
					this.port.postMessage(this.block.slice(0));
					this.fill = 0;
				}
			}
		}
		return true;
	}
}

registerProcessor('take-recorder', TakeRecorder);
