// Hold-to-talk recording with MediaRecorder: startRecording() opens the microphone and
// resolves to {stop(): Promise<Blob>, extension}. The track is closed when recording stops.

const TYPES = [
  ["audio/webm;codecs=opus", "webm"],
  ["audio/ogg;codecs=opus", "ogg"],
  ["audio/mp4", "mp4"],
];

export async function startRecording() {
  if (!navigator.mediaDevices?.getUserMedia) throw new Error("this browser gives no microphone access");
  if (typeof MediaRecorder === "undefined") throw new Error("this browser cannot record audio");
  const stream = await navigator.mediaDevices.getUserMedia({ audio: true });
  const [mimeType, extension] = TYPES.find(([t]) => MediaRecorder.isTypeSupported(t)) || ["", "webm"];
  const recorder = new MediaRecorder(stream, mimeType ? { mimeType } : {});
  const chunks = [];
  recorder.addEventListener("dataavailable", (e) => { if (e.data.size) chunks.push(e.data); });
  recorder.start();
  return {
    extension,
    stop: () => new Promise((resolve) => {
      recorder.addEventListener("stop", () => {
        stream.getTracks().forEach((t) => t.stop());
        resolve(new Blob(chunks, { type: recorder.mimeType || mimeType }));
      }, { once: true });
      recorder.stop();
    }),
  };
}
