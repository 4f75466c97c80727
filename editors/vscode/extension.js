// Starts `robolang lsp` for AL, AML, task and GDP files (vscode-languageclient over stdio).
const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const settings = vscode.workspace.getConfiguration("robolang");
  const [command, ...args] = settings.get("command");
  client = new LanguageClient(
    "robolang", "robolang",
    { command, args },
    {
      documentSelector: ["al", "aml", "task", "gdp"].map((language) => ({ scheme: "file", language })),
      initializationOptions: { cell: settings.get("cell") },
    },
  );
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
